// Testbench models of a UART line (8N1): a driver that turns bytes into line levels cycle
// by cycle, and a receiver that samples a line mid-bit. Written from the 8N1 definition,
// independently of the board's receiver and transmitter.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

namespace tailor::tb {

class uart_driver {
 public:
  explicit uart_driver(int cycles_per_bit) : cycles_per_bit_(cycles_per_bit) {}
  void send(const std::vector<std::uint8_t>& bytes) { queue_.insert(queue_.end(), bytes.begin(), bytes.end()); }
  bool idle() const { return queue_.empty() && bit_ < 0; }
  std::size_t pending() const { return queue_.size(); }
  // The line level for this cycle, then advance one cycle.
  bool step() {
    if (bit_ < 0) {
      if (queue_.empty()) return true;
      current_ = queue_.front();
      queue_.pop_front();
      bit_ = 0;
      count_ = 0;
    }
    const bool level = bit_ == 0 ? false : bit_ <= 8 ? ((current_ >> (bit_ - 1)) & 1) != 0 : true;
    if (++count_ == cycles_per_bit_) {
      count_ = 0;
      if (++bit_ == 10) bit_ = -1;
    }
    return level;
  }

 private:
  int cycles_per_bit_;
  std::deque<std::uint8_t> queue_;
  std::uint8_t current_ = 0;
  int bit_ = -1, count_ = 0;
};

class uart_receiver {
 public:
  explicit uart_receiver(int cycles_per_bit) : cycles_per_bit_(cycles_per_bit) {}
  // One cycle of the line.
  void step(bool level) {
    if (!busy_) {
      if (!level && last_) {  // falling edge: a start bit
        busy_ = true;
        count_ = 0;
        bit_ = 0;
        value_ = 0;
      }
    } else if (++count_ == cycles_per_bit_ / 2 + bit_ * cycles_per_bit_) {
      if (bit_ >= 1 && bit_ <= 8) value_ |= static_cast<std::uint8_t>(level ? 1 << (bit_ - 1) : 0);
      if (bit_ == 9) {
        if (level) bytes.push_back(value_);
        else ++framing_errors;
        busy_ = false;
      }
      ++bit_;
    }
    last_ = level;
  }
  std::vector<std::uint8_t> bytes;
  int framing_errors = 0;

 private:
  int cycles_per_bit_;
  bool busy_ = false, last_ = true;
  int count_ = 0, bit_ = 0;
  std::uint8_t value_ = 0;
};

}  // namespace tailor::tb
