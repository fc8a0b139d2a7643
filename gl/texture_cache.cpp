// The texture cache's placement and eviction.
#include "gl/texture_cache.hpp"

namespace tailor::gl {

std::optional<std::uint32_t> texture_cache::first_fit(std::uint32_t words) const {
  std::uint32_t at = 0;
  for (const auto& [base, size] : used_) {
    if (base - at >= words) return at;
    at = base + size;
  }
  if (capacity_ - at >= words) return at;
  return std::nullopt;
}

void texture_cache::evict(std::map<key, entry>::iterator it) {
  ++counts_.evictions;
  used_.erase(it->second.base);
  recency_.erase(it->second.recency);
  entries_.erase(it);
}

void texture_cache::forget(std::uint32_t name) {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (it->first.name == name) {
      used_.erase(it->second.base);
      recency_.erase(it->second.recency);
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace tailor::gl
