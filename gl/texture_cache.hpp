// The driver's software texture cache (Styles & Luk, section 7): which textures sit where in
// the texture bank's region, placed first-fit, evicted least recently used, uploaded only on a
// miss; hits, misses, evictions and bytes counted.
#pragma once

#include <cstdint>
#include <iterator>
#include <list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace tailor::gl {

struct texture_cache_counts {
  long long hits = 0, misses = 0, evictions = 0, bytes_uploaded = 0;
};

class texture_cache {
 public:
  // A texture's identity: its name and the generation of its texels (a new image is a new key).
  struct key {
    std::uint32_t name = 0;
    std::uint64_t generation = 0;
    auto operator<=>(const key&) const = default;
  };
  struct placement {
    std::uint32_t base = 0;
    bool uploaded = false;  // a miss: the caller writes the texels at base
  };

  explicit texture_cache(std::uint32_t capacity_words) : capacity_(capacity_words) {}

  // The texture's place, for `words` words. `in_use(key)` says which cached textures the
  // batch being built still needs (those are not evicted). Empty when it cannot be placed
  // without evicting one of those: the caller sends its batch (in_use then holds none) and
  // asks again. Throws if the texture is larger than the whole region.
  template <class InUse>
  std::optional<placement> place(const key& k, std::uint32_t words, InUse&& in_use);

  void forget(std::uint32_t name);  // a deleted texture: its words are free
  const texture_cache_counts& counts() const { return counts_; }
  std::uint32_t capacity() const { return capacity_; }

 private:
  struct entry {
    std::uint32_t base = 0, words = 0;
    std::list<key>::iterator recency;
  };
  std::optional<std::uint32_t> first_fit(std::uint32_t words) const;
  void evict(std::map<key, entry>::iterator it);

  std::uint32_t capacity_;
  std::map<key, entry> entries_;
  std::map<std::uint32_t, std::uint32_t> used_;  // base -> words, for first fit
  std::list<key> recency_;                       // most recently used first
  texture_cache_counts counts_;
};

template <class InUse>
std::optional<texture_cache::placement> texture_cache::place(const key& k, std::uint32_t words, InUse&& in_use) {
  if (words > capacity_) {
    throw std::length_error("texture cache: a texture of " + std::to_string(words) + " words is larger than the texture region's " +
                            std::to_string(capacity_));
  }
  if (const auto it = entries_.find(k); it != entries_.end()) {
    ++counts_.hits;
    recency_.splice(recency_.begin(), recency_, it->second.recency);
    return placement{it->second.base, false};
  }
  for (;;) {
    if (const auto base = first_fit(words)) {
      ++counts_.misses;
      counts_.bytes_uploaded += 4LL * words;
      recency_.push_front(k);
      entries_[k] = {*base, words, recency_.begin()};
      used_[*base] = words;
      return placement{*base, true};
    }
    // Evict the least recently used texture the batch does not need.
    auto victim = recency_.end();
    for (auto r = recency_.rbegin(); r != recency_.rend(); ++r) {
      if (!in_use(*r)) {
        victim = std::prev(r.base());
        break;
      }
    }
    if (victim == recency_.end()) return std::nullopt;
    evict(entries_.find(*victim));
  }
}

}  // namespace tailor::gl
