// A model of an RC1000-PP-like board: four 512K x 32-bit SRAM banks, each switched to the
// FPGA or to the host; one access per bank per cycle; a PCI bus-master DMA for the host.
//
// An access by the side that does not own a bank is an error: counted, reported, never
// applied. FPGA reads return their word in the next cycle.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <cstdlib>
#include <memory>
#include <vector>

namespace tailor::tb {

enum class bank_owner { host, fpga };

struct bank_access {
  std::uint32_t addr = 0;
  std::uint32_t wdata = 0;
  std::uint32_t byte_enable = 0;
  bool write = false;
  bool read = false;
};

struct bank_counters {
  long long fpga_reads = 0, fpga_writes = 0;
  long long host_words_written = 0, host_words_read = 0;
  long long violations = 0;   // accesses by the side that does not own the bank (not applied)
  long long out_of_range = 0; // addresses beyond 512K words (not applied)
};

// PCI DMA: 33 MHz x 32 bits, a burst of up to 256 words after a set-up of 16 bus cycles.
struct dma_timing {
  double clock_hz = 33e6;
  int burst_words = 256;
  int burst_setup_cycles = 16;
  long long cycles_for(long long words) const {
    const long long bursts = (words + burst_words - 1) / burst_words;
    return words + bursts * burst_setup_cycles;
  }
};

class board {
 public:
  static constexpr std::uint32_t words_per_bank = 512 * 1024;
  static constexpr int banks = 4;

  board();

  void give(int bank, bank_owner owner) { owner_[static_cast<std::size_t>(bank)] = owner; }
  void give_all(bank_owner owner) {
    for (int b = 0; b < banks; ++b) give(b, owner);
  }
  bank_owner owner(int bank) const { return owner_[static_cast<std::size_t>(bank)]; }

  // FPGA side: one cycle of requests; read data of the previous cycle.
  const std::array<std::uint32_t, banks>& read_data() const { return read_data_; }
  void fpga_cycle(const std::array<bank_access, banks>& requests);

  // Host side, through the DMA: whole blocks of words, timed and counted.
  void host_write(int bank, std::uint32_t addr, const std::vector<std::uint32_t>& words);
  std::vector<std::uint32_t> host_read(int bank, std::uint32_t addr, std::uint32_t count);

  const bank_counters& counters() const { return counters_; }
  long long dma_cycles() const { return dma_cycles_; }
  long long dma_bytes() const { return dma_bytes_; }
  const dma_timing& dma() const { return dma_; }
  void reset_counters() {
    counters_ = {};
    dma_cycles_ = dma_bytes_ = 0;
  }
  std::uint32_t peek(int bank, std::uint32_t addr) const { return memory_[static_cast<std::size_t>(bank)][addr]; }

 private:
  // Zeroed by calloc: the kernel gives zero pages on first touch, so a board costs nothing
  // for the banks' words a frame never uses (2 MB each; a frame touches a few KB).
  struct free_words {
    void operator()(std::uint32_t* p) const { std::free(p); }
  };
  std::array<std::unique_ptr<std::uint32_t[], free_words>, banks> memory_;
  std::array<bank_owner, banks> owner_;
  std::array<std::uint32_t, banks> read_data_{};
  bank_counters counters_;
  dma_timing dma_;
  long long dma_cycles_ = 0, dma_bytes_ = 0;
};

}  // namespace tailor::tb
