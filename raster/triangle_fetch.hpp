// The triangle fetch: each triangle's packed words striped over the four banks (the command
// bank and the texture, depth and colour banks past their contents), a group of one word
// from each read in a cycle that the fill leaves all of them free, assembled and held until
// setup takes the triangle.
#pragma once

#include <array>
#include <string>

#include "raster/bank_request.hpp"
#include "raster/packing.hpp"
#include "raster/triangle.hpp"

namespace tailor::raster {

using namespace hls::literals;

// Where a triangle's words are (docs/banks.md): word k of triangle i in bank banks[k % 4]
// at base + i * groups + k / 4. The fill has the texture, depth and colour banks first; the
// command list takes the cycles it leaves them all, so a setup-limited frame reads four
// words a cycle and a fill-limited one few.
template <class C>
struct triangle_layout {
  static constexpr std::array<int, 4> banks{C::spec.banks.commands, C::spec.banks.texture, C::spec.banks.depth, C::spec.banks.frame};
  static constexpr int bank_count = static_cast<int>(banks.size());
  static constexpr int words = packed_words<input_triangle<C, hls::value_domain>>;
  static constexpr int groups = (words + bank_count - 1) / bank_count;
  static constexpr int bank_of(int k) { return banks[static_cast<std::size_t>(k % bank_count)]; }
  static constexpr std::uint32_t address_of(std::uint32_t base, std::uint32_t i, int k) {
    return base + i * static_cast<std::uint32_t>(groups) + static_cast<std::uint32_t>(k / bank_count);
  }
};

template <class C, class D>
struct triangle_fetch : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  using layout = triangle_layout<C>;
  static constexpr int words_per_item = layout::words;
  static constexpr int groups = layout::groups;
  static constexpr int N = layout::bank_count;
  static constexpr int group_bits = hls::clog2(groups + 1);
  using item_words = std::array<uint<32>, words_per_item>;
  using group_number = uint<group_bits>;

  hls::in<bit> clear{this, "clear"};                        // start from triangle 0 (a frame starts)
  hls::in<triangle_id<C, D>> triangles{this, "triangles"};  // triangles in the list
  hls::in<uint<19>> base{this, "base"};                     // the list's first word in each bank
  hls::in<std::array<bit, N>> bank_free{this, "bank_free"};  // the fill leaves the bank this cycle
  hls::in<std::array<uint<32>, N>> bank_rdata{this, "bank_rdata"};  // the words read the cycle before
  hls::stream_out<item_words> item{this, "triangle"};       // a triangle's words, packed (packing.hpp)
  hls::out<std::array<bank_request<D>, N>> bank{this, "bank"};
  hls::out<bit> busy{this, "busy"};  // words of the list are still to be read
  hls::out<bit> done{this, "done"};  // every triangle was read and taken

  hls::reg<uint<19>> address{this, "address"};
  hls::reg<triangle_id<C, D>> fetched{this, "fetched"};  // triangles whose reads are all out
  hls::reg<group_number> next_group{this, "next_group"};
  hls::reg<bit> reading{this, "reading", 0_c};  // a group's reads are out; its words arrive now
  hls::reg<group_number> arriving{this, "arriving"};
  hls::reg<item_words> words{this, "words"};
  hls::reg<item_words> held{this, "held"};
  hls::reg<bit> assembled{this, "assembled", 0_c};

  std::string module_name() const override { return std::string("triangle_fetch_") + C::name; }
  std::string source_header() const override { return "raster/triangle_fetch.hpp"; }
  std::string purpose() const override {
    return "triangle fetch: " + std::to_string(words_per_item) + " words a triangle striped over " + std::to_string(N) +
           " banks, a group of " + std::to_string(N) + " words a cycle the banks are free";
  }
  std::string timing() const override {
    return "a group a cycle while its banks are free; a triangle is offered the cycle after its last group arrives, " +
           std::to_string(groups) + " cycles a triangle at best";
  }

 protected:
  void behaviour() override {
    const bit last_group = hls::name(next_group == hls::constant<groups - 1>{}, "last_group");
    const bit items_left = hls::name(fetched < triangles, "items_left");
    bit all_free = 1_c;
    for (int b = 0; b < N; ++b) all_free = all_free & bank_free[b];
    item.valid = assembled;
    item.data = held;

    // The last group of a triangle waits while the one before is held and not taken: its
    // words would arrive over the held ones.
    std::array<bank_request<D>, N> requests;
    const bit issue = hls::name(items_left & all_free & !(last_group & assembled & !item.ready), "issue");
    reading.next = issue;
    hls::when(issue, [&] {
      for (int b = 0; b < N; ++b) {
        requests[static_cast<std::size_t>(b)].addr = hls::wrap<uint<bank_address_bits>>(base + address);
        requests[static_cast<std::size_t>(b)].read = 1_c;
      }
      arriving.next = next_group;
      address.next = hls::wrap<uint<19>>(address + 1_c);
      hls::when(last_group, [&] {
        next_group.next = 0_c;
        fetched.next = hls::wrap<triangle_id<C, hls::value_domain>>(fetched + 1_c);
      }).otherwise([&] { next_group.next = hls::wrap<group_number>(next_group + 1_c); });
    });
    bank = requests;

    hls::when(item.fire(), [&] { assembled.next = 0_c; });
    hls::when(reading, [&] {
      item_words updated = words;
      for (int g = 0; g < groups; ++g) {
        hls::when(arriving == group_number(g), [&] {
          for (int b = 0; b < N && g * N + b < words_per_item; ++b) updated[static_cast<std::size_t>(g * N + b)] = bank_rdata[b];
        });
      }
      words.next = updated;
      hls::when(arriving == hls::constant<groups - 1>{}, [&] {
        held.next = updated;
        assembled.next = 1_c;
      });
    });
    hls::when(clear, [&] {
      address.next = 0_c;
      fetched.next = 0_c;
      next_group.next = 0_c;
    });
    busy = items_left;
    done = !items_left & !reading & !assembled;
  }
};

}  // namespace tailor::raster
