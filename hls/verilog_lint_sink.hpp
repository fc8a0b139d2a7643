// The emitter's record of which bits of each declared signal are read, for the lint sink
// `_unused` that shows Verilator's -Wall every unread bit is meant to be unread.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace hls::net {

class bit_usage {
 public:
  void declare(const std::string& name, int width) {
    if (!used_.count(name)) order_.push_back(name);
    used_[name].assign(static_cast<std::size_t>(width), false);
  }
  void mark(const std::string& name, int lo, int hi) {
    auto it = used_.find(name);
    if (it == used_.end()) return;
    for (int i = lo; i <= hi; ++i) it->second[static_cast<std::size_t>(i)] = true;
  }
  void mark_all(const std::string& name) {
    auto it = used_.find(name);
    if (it == used_.end()) return;
    std::fill(it->second.begin(), it->second.end(), true);
  }
  // Unread bits as Verilog primaries, in declaration order.
  std::vector<std::string> unused_parts() const {
    std::vector<std::string> parts;
    for (const auto& name : order_) {
      const auto& bits = used_.at(name);
      const int w = static_cast<int>(bits.size());
      if (std::none_of(bits.begin(), bits.end(), [](bool b) { return b; })) {
        parts.push_back(name);
        continue;
      }
      for (int i = w - 1; i >= 0;) {
        if (bits[static_cast<std::size_t>(i)]) {
          --i;
          continue;
        }
        int lo = i;
        while (lo > 0 && !bits[static_cast<std::size_t>(lo - 1)]) --lo;
        parts.push_back(lo == i ? fmt::format("{}[{}]", name, i) : fmt::format("{}[{}:{}]", name, i, lo));
        i = lo - 1;
      }
    }
    return parts;
  }

 private:
  std::map<std::string, std::vector<bool>> used_;
  std::vector<std::string> order_;
};

}  // namespace hls::net
