// Running a frame on a view of the rasteriser (cycle model, netlist or RTL) against the
// board model: the host writes the command list, hands the banks over, waits for done and
// reads the frame back (memory map in docs/banks.md).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hls/netlist.hpp"
#include "raster/csim.hpp"
#include "tb/board.hpp"
#include "tb/view.hpp"

namespace tailor::tb {

using ir = raster::ir_config;

// The partition: what runs in the FPGA.
enum class partition { all_hardware = 0, fill_only = 1 };
const char* partition_name(partition p);

// What the host writes to the board for one frame, and the control registers.
struct board_image {
  struct block {
    int bank;
    std::uint32_t addr;
    std::vector<std::uint32_t> words;
  };
  std::vector<block> blocks;
  std::map<std::string, hls::u128> control;  // input ports by name (control_*)
  long long command_words = 0;  // words of triangles, records or span entries
  long long texture_words = 0;
};

inline constexpr std::uint32_t command_base = 0x10000;

board_image prepare(const raster::frame_job<ir>& job, partition p, raster::csim<ir>* host_side = nullptr);

struct run_result {
  std::vector<std::uint16_t> frame;
  std::map<std::string, std::uint64_t> status;  // status_* outputs at done
  bank_counters bank;
  long long dma_cycles = 0, dma_bytes = 0;
  std::uint64_t cycles = 0;  // device cycles from start to done
  bool finished = false;
};

// Port names of the top (the same in every view).
struct port_names {
  std::vector<std::string> inputs, outputs;
  static port_names of(const hls::net::design& d);
};

run_result run_frame(view& device, const port_names& ports, const board_image& image, int reset_cycles,
                     std::uint64_t max_cycles = 2'000'000);

std::vector<std::uint16_t> read_frame(board& b);

}  // namespace tailor::tb
