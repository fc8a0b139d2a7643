// The command fetch: the items of a command list read from the four banks, a group of four
// words (one from each bank) a cycle, assembled and held until their consumer takes them.
#pragma once

#include <algorithm>
#include <array>
#include <string>

#include "raster/bank_request.hpp"
#include "raster/insert_unit.hpp"
#include "raster/packing.hpp"
#include "raster/shade.hpp"

namespace tailor::raster {

using namespace hls::literals;

// The command lists' items, striped over the banks (docs/banks.md): word 4k + b of item i in
// bank b at base + i * groups + k. Mode 0 lists triangles; mode 1 shading records, then the
// span database entries right after the records.
template <class C>
struct command_lists {
  using V = hls::value_domain;
  static constexpr int triangle_words = packed_words<input_triangle<C, V>>;
  static constexpr int triangle_groups = (triangle_words + bank_count - 1) / bank_count;
  static constexpr int record_words = packed_words<shading_record<C, V>>;
  static constexpr int record_groups = (record_words + bank_count - 1) / bank_count;
  static_assert(packed_words<loaded_entry<C, V>> <= bank_count, "a span database entry must fit one bank group");
  static constexpr int entry_groups = 1;
  static constexpr int max_groups = std::max(triangle_groups, record_groups);
  static constexpr int group_bits = hls::clog2(max_groups + 1);
  static constexpr int item_words = bank_count * max_groups;

  // Which list the fetch reads (`none`: it reads nothing).
  static constexpr int triangles = 0, records = 1, entries = 2, none = 3;
};

template <class C, class D>
struct command_fetch : hls::block<D> {
  using bit = hls::uint<1, D>;
  using L = command_lists<C>;
  using group = hls::uint<L::group_bits, D>;
  using item_words = std::array<hls::uint<32, D>, L::item_words>;

  hls::in<hls::uint<2, D>> list{this, "list_id"};  // command_lists: triangles, records, entries, none
  hls::in<bit> clear{this, "clear"};            // start from item 0 (a frame starts)
  hls::in<triangle_id<C, D>> triangles{this, "triangles"};  // items in the triangle or record list
  hls::in<hls::uint<16, D>> entries{this, "entries"};       // items in the entry list
  hls::in<hls::uint<19, D>> base{this, "base"};             // first word of the lists in every bank
  hls::in<std::array<hls::uint<32, D>, bank_count>> bank_rdata{this, "bank_rdata"};
  hls::stream_out<item_words> item{this, "item"};  // an item's words, packed (packing.hpp)
  hls::out<std::array<bank_request<D>, bank_count>> bank{this, "bank"};
  hls::out<bit> busy{this, "busy"};  // items of the list are still to be read
  hls::out<bit> done{this, "done"};  // every item of the list was read and taken

  hls::reg<hls::uint<16, D>> fetch_index{this, "fetch_index"};
  hls::reg<group> fetch_group{this, "fetch_group"};
  hls::reg<bit> reading{this, "reading", 0_c};  // a group read is out; its words arrive now
  hls::reg<group> arriving_group{this, "arriving_group"};
  hls::reg<item_words> words{this, "words"};   // the groups of the item being read
  hls::reg<item_words> held{this, "held"};     // the last complete item
  hls::reg<bit> assembled{this, "assembled", 0_c};  // `held` is an item not yet taken

  std::string module_name() const override { return std::string("command_fetch_") + C::name; }
  std::string source_header() const override { return "raster/command_fetch.hpp"; }
  std::string purpose() const override {
    return "command fetch: a list's items from the four banks, one group of four words a cycle";
  }
  std::string timing() const override {
    return "a group's words arrive the cycle after its read; an item is offered the cycle after its last group";
  }

 protected:
  void behaviour() override {
    const auto is = [&](int l) { return list == hls::uint<2, D>(l); };
    const bit active = !is(L::none);
    const auto groups = hls::select(is(L::triangles), group(L::triangle_groups),
                                    hls::select(is(L::records), group(L::record_groups), group(L::entry_groups)));
    const auto items = hls::select(is(L::entries), entries, hls::uint<16, D>(triangles));
    // Records follow the triangles' space; entries follow the records.
    const auto region = hls::select(is(L::entries), hls::uint<19, D>(triangles) * hls::constant<L::record_groups>{},
                                    hls::uint<19, D>(0_c));
    const auto item_offset = hls::wrap<hls::uint<19>>(fetch_index * groups);
    const bit last_group = fetch_group == hls::wrap<hls::uint<L::group_bits>>(groups - 1_c);
    const bit items_left = fetch_index < items;
    item.valid = assembled;
    item.data = held;

    // Issue the next group. The last group of an item waits while the item before it is
    // held, even one taken this cycle: its words would arrive over the held ones.
    std::array<bank_request<D>, bank_count> requests;
    reading.next = 0_c;
    hls::when(active & items_left & !(last_group & assembled), [&] {
      for (int b = 0; b < bank_count; ++b) {
        requests[b].addr = hls::wrap<hls::uint<19>>(base + region + item_offset + fetch_group);
        requests[b].read = 1_c;
      }
      reading.next = 1_c;
      arriving_group.next = fetch_group;
      hls::when(last_group, [&] {
        fetch_group.next = 0_c;
        fetch_index.next = hls::wrap<hls::uint<16>>(fetch_index + 1_c);
      }).otherwise([&] { fetch_group.next = hls::wrap<hls::uint<L::group_bits>>(fetch_group + 1_c); });
    });
    bank = requests;

    // The words of the group read last cycle; with the last group the item is complete.
    hls::when(item.fire(), [&] { assembled.next = 0_c; });
    hls::when(reading, [&] {
      item_words updated = words;
      for (int g = 0; g < L::max_groups; ++g) {
        hls::when(arriving_group == group(g), [&] {
          for (int b = 0; b < bank_count; ++b) updated[static_cast<std::size_t>(g * bank_count + b)] = bank_rdata[b];
        });
      }
      words.next = updated;
      hls::when(arriving_group == hls::wrap<hls::uint<L::group_bits>>(groups - 1_c), [&] {
        held.next = updated;
        assembled.next = 1_c;
      });
    });
    const bit fetched_all = !items_left & !reading & !assembled;
    // A frame starts at item 0; so do the entries after the records (the top moves on to
    // them in the same cycle).
    hls::when(clear | (is(L::records) & fetched_all), [&] {
      fetch_index.next = 0_c;
      fetch_group.next = 0_c;
    });
    busy = active & items_left;
    done = fetched_all;
  }
};

}  // namespace tailor::raster
