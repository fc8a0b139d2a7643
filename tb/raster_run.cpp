// Host driver for one frame: command lists per partition, the cycle loop, frame readback.
#include "tb/raster_run.hpp"

#include <stdexcept>

#include "raster/packing.hpp"
#include "raster/top.hpp"
#include "tb/bank_ports.hpp"

namespace tailor::tb {

namespace {

using V = hls::value_domain;

// Writes an item's words striped over the four banks: word 4k + b to bank b at addr + k.
void stripe(board_image& img, std::uint32_t addr, const std::vector<std::uint32_t>& words, int groups) {
  for (int b = 0; b < board::banks; ++b) {
    std::vector<std::uint32_t> column;
    for (int k = 0; k < groups; ++k) {
      const std::size_t i = static_cast<std::size_t>(4 * k + b);
      column.push_back(i < words.size() ? words[i] : 0);
    }
    img.blocks.push_back({b, addr, column});
  }
}

template <class T>
void set_leaves(std::map<std::string, hls::u128>& ports, const std::string& prefix, const T& value) {
  auto copy = value;
  hls::for_each_leaf(copy, [&](auto& leaf, const std::string& suffix, const std::string&) {
    ports[prefix + suffix] = leaf.to_bits();
  });
}

}  // namespace

const char* partition_name(partition p) {
  return p == partition::all_hardware ? "all in hardware" : "setup and span insertion on the host";
}

board_image prepare(const raster::frame_job<ir>& job, partition p, raster::csim<ir>* host_side) {
  using lists = raster::command_lists<ir>;
  board_image img;
  raster::raster_control<ir, V> control;
  control.start = hls::uint<1>(1);
  control.mode = hls::uint<1>(p == partition::fill_only ? 1 : 0);
  control.command_base = hls::uint<19>(command_base);
  control.constants = job.constants;
  if (job.triangles.size() > static_cast<std::size_t>(ir::max_triangles)) {
    throw std::invalid_argument("prepare: more triangles than the configuration's triangle ids hold");
  }
  control.triangles = hls::uint<ir::triangle_bits>(job.triangles.size());
  if (p == partition::all_hardware) {
    for (std::size_t i = 0; i < job.triangles.size(); ++i) {
      const auto words = raster::pack(job.triangles[i]);
      stripe(img, command_base + static_cast<std::uint32_t>(i * lists::triangle_groups), words, lists::triangle_groups);
      img.command_words += static_cast<long long>(words.size());
    }
  } else {
    raster::csim<ir> local;
    raster::csim<ir>& sim = host_side ? *host_side : local;
    std::vector<std::uint16_t> ignored;
    sim.render(job, ignored);
    const auto& records = sim.records();
    for (std::size_t i = 0; i < records.size(); ++i) {
      const auto words = raster::pack(raster::shading_of<ir>(records[i]));
      stripe(img, command_base + static_cast<std::uint32_t>(i * lists::record_groups), words, lists::record_groups);
      img.command_words += static_cast<long long>(words.size());
    }
    std::uint32_t entry = 0;
    const std::uint32_t entries_base = command_base + static_cast<std::uint32_t>(records.size() * lists::record_groups);
    for (int y = 0; y < ir::height; ++y) {
      const auto& line = sim.line(y);
      for (int k = 0; k < line.count; ++k) {
        raster::loaded_entry<ir, V> e;
        e.entry = line.entry[static_cast<std::size_t>(k)];
        e.y = raster::line_y<ir, V>(y);
        e.index = hls::uint<ir::x_bits>(k);
        e.last = hls::uint<1>(k + 1 == line.count);
        const auto words = raster::pack(e);
        stripe(img, entries_base + entry, words, 1);
        img.command_words += static_cast<long long>(words.size());
        ++entry;
      }
    }
    control.entries = hls::uint<16>(entry);
  }
  if (!job.texture_words.empty()) {
    img.blocks.push_back({0, job.texture_base, job.texture_words});
    img.texture_words = static_cast<long long>(job.texture_words.size());
  }
  set_leaves(img.control, "control", control);
  return img;
}

port_names port_names::of(const hls::net::design& d) {
  port_names p;
  for (const auto& x : d.top().inputs) p.inputs.push_back(x.name);
  for (const auto& x : d.top().outputs) p.outputs.push_back(x.name);
  return p;
}

std::vector<std::uint16_t> read_frame(board& b) {
  constexpr int groups = ir::groups_per_line;
  std::vector<std::vector<std::uint32_t>> banks;
  for (int k = 1; k <= raster::frame_banks<ir>; ++k) banks.push_back(b.host_read(k, 0, ir::height * groups));
  std::vector<std::uint16_t> frame(static_cast<std::size_t>(ir::width) * ir::height);
  for (int y = 0; y < ir::height; ++y) {
    for (int x = 0; x < ir::width; ++x) {
      const int g = x / ir::lanes, lane = x % ir::lanes;
      const std::uint32_t word = banks[static_cast<std::size_t>(lane / 2)][static_cast<std::size_t>(y * groups + g)];
      frame[static_cast<std::size_t>(y) * ir::width + x] = static_cast<std::uint16_t>((word >> (16 * (lane % 2))) & 0x3fff);
    }
  }
  return frame;
}

run_result run_frame(view& device, const port_names& ports, const board_image& image, int reset_cycles,
                     std::uint64_t max_cycles) {
  board b;
  for (const auto& blk : image.blocks) b.host_write(blk.bank, blk.addr, blk.words);
  b.give_all(bank_owner::fpga);
  std::map<std::string, std::size_t> in_index, out_index;
  for (std::size_t i = 0; i < ports.inputs.size(); ++i) in_index[ports.inputs[i]] = i;
  for (std::size_t i = 0; i < ports.outputs.size(); ++i) out_index[ports.outputs[i]] = i;
  auto input = [&](const std::string& n) {
    auto it = in_index.find(n);
    if (it == in_index.end()) throw std::logic_error("run_frame: no input port " + n);
    return it->second;
  };
  auto output = [&](const std::string& n) {
    auto it = out_index.find(n);
    if (it == out_index.end()) throw std::logic_error("run_frame: no output port " + n);
    return it->second;
  };
  const bank_ports banks(input, output);
  const std::size_t done = output("status_done");
  const std::size_t start = input("control_start");
  run_result result;
  std::uint64_t started = 0;
  for (std::uint64_t cycle = 0; cycle < max_cycles + static_cast<std::uint64_t>(reset_cycles); ++cycle) {
    const bool reset = cycle < static_cast<std::uint64_t>(reset_cycles);
    for (std::size_t i = 0; i < ports.inputs.size(); ++i) device.set_input(i, 0);
    if (!reset) {
      for (const auto& [name, value] : image.control) device.set_input(input(name), value);
      device.set_input(start, cycle == static_cast<std::uint64_t>(reset_cycles) ? 1 : 0);
      if (started == 0) started = cycle;
    }
    banks.give_read_data(device, b);
    device.eval();
    if (!reset && cycle > started && device.output(done)) {
      result.finished = true;
      result.cycles = cycle - started;
      for (std::size_t i = 0; i < ports.outputs.size(); ++i) {
        if (ports.outputs[i].rfind("status_", 0) == 0) result.status[ports.outputs[i].substr(7)] = static_cast<std::uint64_t>(device.output(i));
      }
      break;
    }
    const auto access = banks.requests(device);
    if (!reset) b.fpga_cycle(access);
    device.clock(reset);
  }
  b.give_all(bank_owner::host);
  result.frame = read_frame(b);
  result.bank = b.counters();
  result.dma_cycles = b.dma_cycles();
  result.dma_bytes = b.dma_bytes();
  return result;
}

}  // namespace tailor::tb
