// Host driver for colour frames: the command bank's triangle list, the texture bank, the
// frame's control registers, the cycle loop and the colour bank's readback.
#include "tb/colour_run.hpp"

#include <algorithm>
#include <stdexcept>

#include "raster/colour_top.hpp"
#include "raster/packing.hpp"

namespace tailor::tb {

namespace {

using V = hls::value_domain;

template <class T>
void set_leaves(std::map<std::string, hls::u128>& ports, const std::string& prefix, const T& value) {
  auto copy = value;
  hls::for_each_leaf(copy, [&](auto& leaf, const std::string& suffix, const std::string&) { ports[prefix + suffix] = leaf.to_bits(); });
}

}  // namespace

template <class C>
colour_session_for<C>::colour_session_for(view& device, const port_names& ports, int reset_cycles)
    : device_(device), ports_(ports), reset_cycles_(reset_cycles) {
  for (std::size_t i = 0; i < ports_.inputs.size(); ++i) in_[ports_.inputs[i]] = i;
  for (std::size_t i = 0; i < ports_.outputs.size(); ++i) out_[ports_.outputs[i]] = i;
  banks_ = std::make_unique<bank_ports>([this](const std::string& n) { return input(n); },
                                        [this](const std::string& n) { return output(n); });
  done_ = output("status_done");
  start_ = input("control_start");
}

template <class C>
std::size_t colour_session_for<C>::input(const std::string& n) const {
  const auto it = in_.find(n);
  if (it == in_.end()) throw std::logic_error("colour_session: no input port " + n);
  return it->second;
}

template <class C>
std::size_t colour_session_for<C>::output(const std::string& n) const {
  const auto it = out_.find(n);
  if (it == out_.end()) throw std::logic_error("colour_session: no output port " + n);
  return it->second;
}

// One clock: inputs, settle, the banks answer the requests, the edge. Returns false, before
// the banks and the edge, when the frame is done.
template <class C>
bool colour_session_for<C>::cycle(bool reset, bool start, bool may_finish, const std::map<std::string, hls::u128>& control) {
  for (std::size_t i = 0; i < ports_.inputs.size(); ++i) device_.set_input(i, 0);
  if (!reset) {
    for (const auto& [name, value] : control) device_.set_input(input(name), value);
    device_.set_input(start_, start ? 1 : 0);
  }
  banks_->give_read_data(device_, board_);
  device_.eval();
  if (may_finish && device_.output(done_)) return false;
  const auto access = banks_->requests(device_);
  if (!reset) board_.fpga_cycle(access);
  device_.clock(reset);
  return true;
}

template <class C>
std::uint32_t colour_command_base(const raster::colour_frame_job<C>& job) {
  const auto used = std::max<std::size_t>(raster::colour_words<C>, job.texture_words.size());
  return static_cast<std::uint32_t>((used + 4095) / 4096 * 4096);
}

template <class C>
long long colour_session_for<C>::write_commands(board& b, const raster::colour_frame_job<C>& job) {
  using layout = raster::triangle_layout<C>;
  const auto base = colour_command_base(job);
  if (base + job.triangles.size() * layout::groups > board::words_per_bank) {
    throw std::invalid_argument("colour_session: " + std::to_string(job.triangles.size()) + " triangles of " +
                                std::to_string(layout::groups) + " words a bank do not fit the banks past word " + std::to_string(base));
  }
  std::array<std::vector<std::uint32_t>, layout::bank_count> commands;
  long long words_written = 0;
  for (const auto& t : job.triangles) {
    const auto words = raster::pack(t);
    for (int g = 0; g < layout::groups; ++g) {
      for (int k = 0; k < layout::bank_count; ++k) {
        const auto w = static_cast<std::size_t>(g * layout::bank_count + k);
        commands[static_cast<std::size_t>(k)].push_back(w < words.size() ? words[w] : 0);
      }
    }
    words_written += static_cast<long long>(words.size());
  }
  for (int k = 0; k < layout::bank_count; ++k) {
    if (!job.triangles.empty()) b.host_write(layout::banks[static_cast<std::size_t>(k)], base, commands[static_cast<std::size_t>(k)]);
  }
  return words_written;
}

template <class C>
std::map<std::string, hls::u128> colour_session_for<C>::control_of(const raster::colour_frame_job<C>& job) {
  raster::colour_control<C, V> control;
  control.triangles = hls::uint<C::triangle_bits>(job.triangles.size());
  control.command_base = hls::uint<19>(colour_command_base(job));
  control.background = hls::uint<32>(raster::colour_csim<C>::background_word(job.background));
  control.depth_function = raster::depth_func_code<V>(job.depth_function);
  control.depth_write = hls::uint<1>(job.depth_write ? 1 : 0);
  control.keep_colour = hls::uint<1>(job.keep_colour ? 1 : 0);
  control.keep_depth = hls::uint<1>(job.keep_depth ? 1 : 0);
  std::map<std::string, hls::u128> ports;
  set_leaves(ports, "control", control);
  return ports;
}

template <class C>
colour_frame_result colour_session_for<C>::render(const raster::colour_frame_job<C>& job, std::uint64_t max_cycles) {
  if (job.triangles.size() > static_cast<std::size_t>(C::max_triangles)) {
    throw std::invalid_argument("colour_session: more triangles than the configuration's triangle ids hold");
  }
  if (!reset_done_ && (job.keep_colour || job.keep_depth)) {
    throw std::invalid_argument("colour_session: the first batch after reset starts a frame (keep_colour and keep_depth 0)");
  }
  colour_frame_result result;
  board_.give_all(bank_owner::host);
  result.command_words = write_commands(board_, job);
  bool new_textures = false;
  if (job.texture_words != textures_ && !job.texture_words.empty()) {
    board_.host_write(C::spec.banks.texture, 0, job.texture_words);
    textures_ = job.texture_words;
    new_textures = reset_done_;  // reset clears the texel cache anyway
  }
  board_.give_all(bank_owner::fpga);
  auto ports = control_of(job);
  ports["control_new_textures"] = new_textures ? 1 : 0;

  if (!reset_done_) {
    for (int c = 0; c < reset_cycles_; ++c) cycle(true, false, false, ports);
    reset_done_ = true;
  }
  for (std::uint64_t c = 0; c <= max_cycles; ++c) {
    if (!cycle(false, c == 0, c > 0, ports)) {
      result.finished = true;
      result.cycles = c;
      for (std::size_t i = 0; i < ports_.outputs.size(); ++i) {
        if (ports_.outputs[i].rfind("status_", 0) == 0) result.status[ports_.outputs[i].substr(7)] = static_cast<std::uint64_t>(device_.output(i));
      }
      break;
    }
  }
  board_.give_all(bank_owner::host);
  result.frame = board_.host_read(C::spec.banks.frame, 0, static_cast<std::uint32_t>(raster::colour_words<C>));
  return result;
}

template std::uint32_t colour_command_base(const raster::colour_frame_job<raster::gv_config>&);
template std::uint32_t colour_command_base(const raster::colour_frame_job<raster::gv32_config>&);
template class colour_session_for<raster::gv_config>;
template class colour_session_for<raster::gv32_config>;

}  // namespace tailor::tb
