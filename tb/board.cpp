// The board's banks, switches and DMA accounting.
#include "tb/board.hpp"

namespace tailor::tb {

board::board() {
  for (auto& m : memory_) {
    m.reset(static_cast<std::uint32_t*>(std::calloc(words_per_bank, sizeof(std::uint32_t))));
    if (!m) throw std::bad_alloc();
  }
  owner_.fill(bank_owner::host);
}

void board::fpga_cycle(const std::array<bank_access, banks>& requests) {
  for (int b = 0; b < banks; ++b) {
    const auto& r = requests[static_cast<std::size_t>(b)];
    if (!r.read && !r.write) continue;
    if (owner_[static_cast<std::size_t>(b)] != bank_owner::fpga) {
      ++counters_.violations;
      continue;
    }
    if (r.addr >= words_per_bank) {
      ++counters_.out_of_range;
      continue;
    }
    auto& word = memory_[static_cast<std::size_t>(b)][r.addr];
    if (r.read) {
      read_data_[static_cast<std::size_t>(b)] = word;
      ++counters_.fpga_reads;
    }
    if (r.write) {
      std::uint32_t mask = 0;
      for (int byte = 0; byte < 4; ++byte) {
        if ((r.byte_enable >> byte) & 1) mask |= 0xffu << (8 * byte);
      }
      word = (word & ~mask) | (r.wdata & mask);
      ++counters_.fpga_writes;
    }
  }
}

void board::host_write(int bank, std::uint32_t addr, const std::vector<std::uint32_t>& words) {
  if (owner_[static_cast<std::size_t>(bank)] != bank_owner::host) {
    counters_.violations += static_cast<long long>(words.size());
    return;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (addr + i >= words_per_bank) {
      ++counters_.out_of_range;
      continue;
    }
    memory_[static_cast<std::size_t>(bank)][addr + i] = words[i];
  }
  counters_.host_words_written += static_cast<long long>(words.size());
  dma_cycles_ += dma_.cycles_for(static_cast<long long>(words.size()));
  dma_bytes_ += 4 * static_cast<long long>(words.size());
}

std::vector<std::uint32_t> board::host_read(int bank, std::uint32_t addr, std::uint32_t count) {
  std::vector<std::uint32_t> out(count, 0);
  if (owner_[static_cast<std::size_t>(bank)] != bank_owner::host) {
    counters_.violations += count;
    return out;
  }
  for (std::uint32_t i = 0; i < count; ++i) {
    if (addr + i < words_per_bank) out[i] = memory_[static_cast<std::size_t>(bank)][addr + i];
  }
  counters_.host_words_read += count;
  dma_cycles_ += dma_.cycles_for(count);
  dma_bytes_ += 4 * static_cast<long long>(count);
  return out;
}

}  // namespace tailor::tb
