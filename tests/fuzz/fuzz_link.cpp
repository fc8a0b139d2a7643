// Fuzz target: the board's link protocol (board/link_protocol.hpp) as its receiver parses it:
// the board core's cycle model (board/display_board.hpp, value domain, 4 clocks a bit) fed
// the input as bytes on a clean 8N1 line. Its memories throw on an access beyond their depth
// or a read and write of one SPRAM in a cycle; the error counters must only grow (they
// saturate), the line must show no framing error, every byte sent must be received, and the
// replies must be clean 8N1 bytes.
#include <fmt/format.h>

#include <array>

#include "board/display_board.hpp"
#include "host/fill_commands.hpp"
#include "host/link.hpp"
#include "host/scene.hpp"
#include "tb/uart_line.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace {

using namespace tailor;
namespace link = host::link;
constexpr int cycles_per_bit = 4;
constexpr std::size_t quiet_cycles = 20;
// After the last byte: a status reply (8 bytes) or a short read-back fits; the sensor stage
// (11 cycles a pixel) and a swap (up to a video frame) do not, and bytes sent while they run
// are counted as lost, which is also a case to fuzz. A fill of the command buffer's fuzzed
// contents runs on for up to fill_cycles more.
constexpr std::size_t drain_cycles = 1000;
constexpr std::size_t fill_cycles = 20000;
constexpr std::size_t wait_cycles = 20000;

link::bytes concat(std::initializer_list<link::bytes> parts) {
  link::bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// A seed: the host waits for the board between commands (the first byte, odd).
std::string paced(const link::bytes& b) { return "\x01" + std::string(b.begin(), b.end()); }

}  // namespace

// The commands of the board tests (tests/cosim/board_cosim_test.cpp), shorter.
std::vector<std::string> tailor::fuzz::builtin_seeds() {
  std::vector<std::uint16_t> pixels;
  for (int i = 0; i < 16; ++i) pixels.push_back(static_cast<std::uint16_t>((i * 2654435761u) & 0x3fff));
  // A command list of one small triangle: short enough for the fuzzer's inputs.
  const auto tiny = host::parse_scene("key 0 pos 0 0 -60 target 0 0 0\nmaterial m\nobject p pyramid size 1 1 1 material m\n",
                                      "tiny.scene", ".");
  host::fill_batch band;
  for (const auto& b : host::prepare_board_frame(tiny, 0, 120).batches)
    if (b.triangles > 0) band = b;
  return {
      paced(concat({link::write_pixels(0, pixels), link::status()})),
      paced(concat({link::write_pixels(60 * 128 + 10, pixels), link::read_pixels(60 * 128 + 10, 4), link::status()})),
      paced(concat({{'X'}, link::write_pixels(16380, pixels), link::status()})),
      paced(concat({link::write_commands(band.words), link::fill(), link::status()})),
      paced(concat({link::status(), link::process(12345, 7, true)})),
      paced(concat({link::status(), link::swap()})),
  };
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using V = hls::value_domain;
  using B = board::display_board<V>;
  if (size == 0) return 0;
  // The first byte says how the host sends the rest: back to back (even), or waiting while
  // the board replies or works (odd; as tailor-link does, up to wait_cycles in all).
  const bool paced = (data[0] & 1) != 0;
  const std::vector<std::uint8_t> bytes(data + 1, data + size);
  B b(cycles_per_bit);
  tb::uart_driver line(cycles_per_bit);
  tb::uart_receiver replies(cycles_per_bit);
  for (int r = 0; r < 2; ++r) {  // reset, with the line idle, as the cosim harness does
    b.rx = hls::uint<1, V>(1);
    b.tick();
    b.commit(true);
  }
  using phase = B::link_phase;
  const auto in = [&](phase p) { return b.link.to_uint64() == static_cast<std::uint64_t>(p); };
  const auto accepting = [&] {
    return in(phase::command) || in(phase::arguments) || in(phase::write);
  };
  std::array<std::uint64_t, 4> last{};
  std::size_t next = 0, received = 0, waited = 0, sent_at = 0;
  try {
    for (std::size_t t = 0;; ++t) {
      if (t >= quiet_cycles && line.idle() && next < bytes.size()) {
        // Paced: the board has the bytes so far (its receiver is a bit time behind the line).
        if (!paced || (received == next && accepting()) || waited >= wait_cycles) {
          line.send({bytes[next++]});
          if (next == bytes.size()) sent_at = t;
        } else {
          ++waited;
        }
      }
      // The end: the last byte taken, then drain_cycles; a fill, a read-back or a reply that
      // is still going may have fill_cycles more.
      const bool all_sent = next == bytes.size() && line.idle();
      const bool finishing = in(phase::fill) || in(phase::read) || in(phase::reply);
      if (all_sent && t >= sent_at + 10 * cycles_per_bit + drain_cycles && (!finishing || t >= sent_at + drain_cycles + fill_cycles))
        break;
      b.rx = hls::uint<1, V>(t < quiet_cycles || line.step() ? 1 : 0);
      b.tick();
      replies.step(b.tx.to_uint64() != 0);
      received += b.rx_unit->byte_valid.to_uint64();
      const std::array<std::uint64_t, 4> now{b.frames_shown.to_uint64(), b.bad_commands.to_uint64(),
                                             b.dropped_pixels.to_uint64(), b.framing_errors.to_uint64()};
      for (std::size_t k = 0; k < now.size(); ++k) {
        if (now[k] < last[k]) fuzz::fail(fmt::format("status count {} went down from {} to {} at cycle {}", k, last[k], now[k], t));
      }
      last = now;
      b.commit();
    }
  } catch (const hls::rule_violation& e) {
    fuzz::fail(std::string("the board core broke a memory rule: ") + e.what());
  }
  if (last[3] != 0) fuzz::fail(fmt::format("{} framing errors on a clean line", last[3]));
  if (received != bytes.size()) fuzz::fail(fmt::format("{} bytes sent, {} received", bytes.size(), received));
  if (replies.framing_errors != 0) fuzz::fail("a reply byte with a framing error");
  if (last[1] > bytes.size()) fuzz::fail("more bad commands than bytes");
  fuzz::note(paced ? "paced" : "back to back");
  fuzz::note(last[1] > 0 ? "some bytes counted as bad commands" : "no bad command");
  if (last[2] > 0) fuzz::note("some words dropped, counted");
  if (!replies.bytes.empty()) fuzz::note("the board replied");
  if (in(phase::fill)) fuzz::note("a fill still running at the end");
  return 0;
}
