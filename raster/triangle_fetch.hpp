// The triangle fetch of a single command bank: each triangle's packed words read one a
// cycle from consecutive addresses, assembled and held until setup takes the triangle.
#pragma once

#include <array>
#include <string>

#include "raster/bank_request.hpp"
#include "raster/packing.hpp"
#include "raster/triangle.hpp"

namespace tailor::raster {

using namespace hls::literals;

template <class C, class D>
struct triangle_fetch : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  static constexpr int words_per_item = packed_words<input_triangle<C, hls::value_domain>>;
  static constexpr int word_bits = hls::clog2(words_per_item + 1);
  using item_words = std::array<uint<32>, words_per_item>;
  using word_number = uint<word_bits>;

  hls::in<bit> clear{this, "clear"};                        // start from triangle 0 (a frame starts)
  hls::in<triangle_id<C, D>> triangles{this, "triangles"};  // triangles in the list
  hls::in<uint<19>> base{this, "base"};                     // the list's first word
  hls::in<uint<32>> bank_rdata{this, "bank_rdata"};         // the word read the cycle before
  hls::stream_out<item_words> item{this, "triangle"};       // a triangle's words, packed (packing.hpp)
  hls::out<bank_request<D>> bank{this, "bank"};
  hls::out<bit> busy{this, "busy"};  // words of the list are still to be read
  hls::out<bit> done{this, "done"};  // every triangle was read and taken

  hls::reg<uint<19>> address{this, "address"};
  hls::reg<triangle_id<C, D>> fetched{this, "fetched"};  // triangles whose reads are all out
  hls::reg<word_number> next_word{this, "next_word"};
  hls::reg<bit> reading{this, "reading", 0_c};  // a read is out; its word arrives now
  hls::reg<word_number> arriving{this, "arriving"};
  hls::reg<item_words> words{this, "words"};
  hls::reg<item_words> held{this, "held"};
  hls::reg<bit> assembled{this, "assembled", 0_c};

  std::string module_name() const override { return std::string("triangle_fetch_") + C::name; }
  std::string source_header() const override { return "raster/triangle_fetch.hpp"; }
  std::string purpose() const override {
    return "triangle fetch from one command bank: " + std::to_string(words_per_item) + " words a triangle, one a cycle";
  }
  std::string timing() const override {
    return "a word a cycle; a triangle is offered the cycle after its last word arrives, " +
           std::to_string(words_per_item) + " cycles a triangle";
  }

 protected:
  void behaviour() override {
    const bit last_word = hls::name(next_word == hls::constant<words_per_item - 1>{}, "last_word");
    const bit items_left = hls::name(fetched < triangles, "items_left");
    item.valid = assembled;
    item.data = held;

    // The last word of a triangle waits while the one before is held and not taken: it
    // would arrive over the held words.
    bank_request<D> request;
    reading.next = 0_c;
    hls::when(items_left & !(last_word & assembled & !item.ready), [&] {
      request.addr = hls::wrap<uint<bank_address_bits>>(base + address);
      request.read = 1_c;
      reading.next = 1_c;
      arriving.next = next_word;
      address.next = hls::wrap<uint<19>>(address + 1_c);
      hls::when(last_word, [&] {
        next_word.next = 0_c;
        fetched.next = hls::wrap<triangle_id<C, hls::value_domain>>(fetched + 1_c);
      }).otherwise([&] { next_word.next = hls::wrap<word_number>(next_word + 1_c); });
    });
    bank = request;

    hls::when(item.fire(), [&] { assembled.next = 0_c; });
    hls::when(reading, [&] {
      item_words updated = words;
      for (int k = 0; k < words_per_item; ++k) {
        hls::when(arriving == word_number(k), [&] { updated[static_cast<std::size_t>(k)] = bank_rdata; });
      }
      words.next = updated;
      hls::when(arriving == hls::constant<words_per_item - 1>{}, [&] {
        held.next = updated;
        assembled.next = 1_c;
      });
    });
    hls::when(clear, [&] {
      address.next = 0_c;
      fetched.next = 0_c;
      next_word.next = 0_c;
    });
    busy = items_left;
    done = !items_left & !reading & !assembled;
  }
};

}  // namespace tailor::raster
