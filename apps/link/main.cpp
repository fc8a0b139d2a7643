// tailor-link: drives the iCEBreaker build over its UART (docs/board.md). For each frame of a
// scene the host runs geometry, setup and span insertion (the bit-accurate C-sim) and sends
// the visible spans and their triangles for the board's serial fill (or, with --upload, the
// finished pixels); the board runs the sensor stage into the back buffer and swaps at
// vertical blank; --verify reads the shown frame back and checks it against the C-sim's
// sensor stage. `--to-file` writes the bytes it would send instead (a dry run).
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "board/link_protocol.hpp"
#include "host/fill_commands.hpp"
#include "host/link.hpp"
#include "host/scene.hpp"
#include "raster/csim.hpp"

namespace {

namespace cmd = tailor::board::link_command;
namespace link = tailor::host::link;

// A serial port in raw 8N1 at one of the FTDI's rates.
class serial_port {
 public:
  serial_port(const std::string& path, int baud) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY);
    if (fd_ < 0) throw std::runtime_error(fmt::format("tailor-link: cannot open {}", path));
    termios t{};
    if (tcgetattr(fd_, &t) != 0) throw std::runtime_error(fmt::format("tailor-link: {} is not a serial port", path));
    cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    t.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
    const speed_t speed = baud == 1000000 ? B1000000 : baud == 115200 ? B115200 : baud == 2000000 ? B2000000 : B0;
    if (speed == B0) throw std::invalid_argument(fmt::format("tailor-link: baud {} is not 115200, 1000000 or 2000000", baud));
    cfsetispeed(&t, speed);
    cfsetospeed(&t, speed);
    if (tcsetattr(fd_, TCSANOW, &t) != 0) throw std::runtime_error(fmt::format("tailor-link: cannot set {} baud on {}", baud, path));
  }
  ~serial_port() { ::close(fd_); }
  void write_all(const link::bytes& b) {
    std::size_t done = 0;
    while (done < b.size()) {
      const auto n = ::write(fd_, b.data() + done, b.size() - done);
      if (n <= 0) throw std::runtime_error(fmt::format("tailor-link: write to {} failed", path_));
      done += static_cast<std::size_t>(n);
    }
  }
  link::bytes read_exactly(std::size_t count, int timeout_ms) {
    link::bytes b;
    while (b.size() < count) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, timeout_ms) <= 0) {
        throw std::runtime_error(fmt::format("tailor-link: {} of {} reply bytes from {} before the timeout", b.size(), count, path_));
      }
      std::uint8_t buf[4096];
      const auto n = ::read(fd_, buf, std::min(sizeof buf, count - b.size()));
      if (n <= 0) throw std::runtime_error(fmt::format("tailor-link: read from {} failed", path_));
      b.insert(b.end(), buf, buf + n);
    }
    return b;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tailor-link: frames of a scene to the iCEBreaker build over its UART"};
  std::string scene_file, device, to_file;
  int first = 0, frames = 1, baud = 1000000, timeout_ms = 5000;
  bool verify = false, raw = false, upload = false;
  app.add_option("scene", scene_file, "scene file (docs/scene.md); none: the built-in fly-by");
  app.add_option("-d,--device", device, "serial port of the board (e.g. /dev/ttyUSB1)");
  app.add_option("--to-file", to_file, "write the bytes to this file instead of a board");
  app.add_option("--first", first, "first frame (default: 0)");
  app.add_option("--frames", frames, "frames to send (default: 1)");
  app.add_option("--baud", baud, "line rate: the build's 1000000 (default), or 115200 / 2000000 for other builds");
  app.add_option("--timeout-ms", timeout_ms, "longest wait for a reply after the last byte is written (default: 5000)");
  app.add_flag("--verify", verify, "read each shown frame back and compare it");
  app.add_flag("--raw", raw, "show the rasteriser's frame without the board's sensor stage");
  app.add_flag("--upload", upload, "send the C-sim's finished pixels instead of spans and triangles for the board's fill");
  CLI11_PARSE(app, argc, argv);
  try {
    if (device.empty() == to_file.empty()) throw std::invalid_argument("tailor-link: give one of --device or --to-file");
    const auto s = scene_file.empty() ? tailor::host::builtin_ir_flyby() : tailor::host::load_scene(scene_file);
    if (first < 0 || frames < 1 || first + frames > s.frames) {
      throw std::invalid_argument(fmt::format("tailor-link: frames {}..{} are not in the scene's 0..{}", first, first + frames - 1, s.frames - 1));
    }
    std::unique_ptr<serial_port> port;
    std::ofstream file;
    if (!device.empty()) port = std::make_unique<serial_port>(device, baud);
    else {
      file.open(to_file, std::ios::binary);
      if (!file) throw std::runtime_error("tailor-link: cannot write " + to_file);
    }
    std::size_t total = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int f = first; f < first + frames; ++f) {
      const auto prepared = tailor::host::prepare_board_frame(s, f);
      const auto& frame = prepared.pixels;
      const auto transactions = upload ? link::show_frame(frame, s.sensor_seed, static_cast<std::uint16_t>(f), !raw)
                                       : link::show_filled_frame(prepared.lists(), s.sensor_seed, static_cast<std::uint16_t>(f), !raw);
      std::size_t frame_bytes = 0;
      for (const auto& t : transactions) {
        frame_bytes += t.out.size();
        if (file.is_open()) {
          file.write(reinterpret_cast<const char*>(t.out.data()), static_cast<std::streamsize>(t.out.size()));
          continue;
        }
        port->write_all(t.out);
        const auto reply = port->read_exactly(t.reply_bytes, timeout_ms);
        if (reply[0] != cmd::processed && reply[0] != cmd::swapped) {
          throw std::runtime_error(fmt::format("tailor-link: frame {}: unexpected reply {:#04x}", f, reply[0]));
        }
      }
      total += frame_bytes;
      if (file.is_open()) {
        std::cerr << fmt::format("frame {}: {} bytes ({:.2f} s on the line at {} baud)\n", f, frame_bytes,
                                 link::line_seconds(frame_bytes, baud), baud);
        continue;
      }
      if (verify) {
        const auto expected = raw ? frame : tailor::raster::csim<tailor::raster::ir_config>::sensor(frame, s.sensor_seed, f);
        port->write_all(link::read_pixels(0, cmd::frame_pixels));
        const auto shown = link::parse_pixels(port->read_exactly(2 * cmd::frame_pixels, timeout_ms));
        if (shown != expected) throw std::runtime_error(fmt::format("tailor-link: frame {}: the board shows a different frame", f));
      }
      std::cerr << fmt::format("frame {}: sent and shown{}\n", f, verify ? ", read back equal" : "");
    }
    if (port) {
      port->write_all(link::status());
      const auto st = link::parse_status(port->read_exactly(cmd::status_bytes, timeout_ms));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << fmt::format("{} frames, {} bytes in {:.2f} s ({:.2f} frames/s); board: {} frames shown, {} bad commands, "
                               "{} dropped pixels, {} framing errors\n",
                               frames, total, seconds, frames / seconds, st.frames_shown, st.bad_commands, st.dropped_pixels,
                               st.framing_errors);
    } else {
      std::cout << fmt::format("{} frames, {} bytes written to {}\n", frames, total, to_file);
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
