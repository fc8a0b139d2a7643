// The depth-buffer unit: per bank word, read the stored depths, test, write back, and give the pass mask.
//
// One access a cycle to the depth bank, read data the cycle after the request. An item (the
// pixels of one bank word: two 16-bit depths or one 24-bit depth) is read (stage 1), its word
// registered as it arrives (stage 2), tested, and written back in stage 2 when a pixel passes
// with depth writes enabled; a write takes the bank from the next read. So a word costs two
// accesses when it is written, one when it is not: 16-bit depth tests a pixel a cycle, 24-bit
// a pixel every two cycles. The read of the item behind can leave before the write of the one
// in front lands (read in stage 1 while stage 2 writes, the word registered a cycle later
// than the write): stage 2 forwards the write of the cycle before when it is to its word.
//
// Fast clear (depth_test.hpp): a new frame takes the next tag, one cycle. Tags run 1 ..
// 2^TagBits - 1; after the last one the unit clears for real, setting every word's tag to 0
// (24-bit: writes 0 to every word of the bank; 16-bit: to every tag in block RAM, the bank
// untouched), one word a cycle, Words cycles, counted in counts.clears. The same clear runs
// after reset, as neither the bank nor the block RAM is reset.
#pragma once

#include <array>
#include <string>
#include <type_traits>

#include "raster/bank_request.hpp"
#include "raster/depth_test.hpp"

namespace tailor::raster {

// A depth buffer: its word format and its size in bank words.
template <class F, int Words>
struct depth_buffer {
  static_assert(Words >= 2 && Words <= (1 << 19), "depth_buffer: the depth buffer must fit one 512K-word bank");
  using format = F;
  static constexpr int words = Words;
  static constexpr int index_bits = hls::clog2(Words);
};

// The depth buffer of a 512x384 frame.
template <class F>
using gv_depth_buffer = depth_buffer<F, 512 * 384 / F::pixels_per_word>;

// The pixels of one bank word, the lower x first; a pixel not covered is not tested.
template <class B, class D>
struct depth_item {
  hls::uint<B::index_bits, D> word;  // word of the depth buffer, from the unit's base
  word_depths<typename B::format, D> depth;
  std::array<hls::uint<1, D>, B::format::pixels_per_word> covered;
  HLS_FIELDS(word, depth, covered)
};

// Which pixels of the word passed: the mask for their colour write.
template <class B, class D>
struct depth_result {
  hls::uint<B::index_bits, D> word;
  std::array<hls::uint<1, D>, B::format::pixels_per_word> pass;
  HLS_FIELDS(word, pass)
};

// Since the last frame started (clears: since reset).
template <class D>
struct depth_counts {
  hls::uint<32, D> tested, passed, failed;  // covered pixels
  hls::uint<32, D> accesses;                // bank reads and writes, the real clear's too
  hls::uint<32, D> forwards;                // stage 2 took the word from the write before
  hls::uint<32, D> clears;                  // real clears at a tag wrap
  HLS_FIELDS(tested, passed, failed, accesses, forwards, clears)
};

template <class B, class D>
struct depth_unit : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  HLS_STATES(depth_phase, clearing, testing);
  using F = typename B::format;
  static constexpr int Words = B::words;
  static constexpr int P = F::pixels_per_word;
  static constexpr int index_bits = hls::clog2(Words);
  static constexpr int queue_depth = 4;  // results; also the most items in flight
  using index = uint<index_bits>;
  using tag_type = uint<F::tag_bits>;
  using item_type = depth_item<B, D>;
  using result_type = depth_result<B, D>;

  hls::stream_in<item_type> in{this, "in"};
  hls::stream_out<result_type> out{this, "out"};
  hls::in<uint<depth_func_bits>> func{this, "func"};  // depth_func: glDepthFunc
  hls::in<bit> write_enable{this, "write_enable"};    // glDepthMask
  hls::in<uint<F::bits>> clear_depth{this, "clear_depth"};  // glClearDepth, held for the frame
  hls::in<uint<19>> base{this, "base"};                     // first word of the buffer in its bank
  hls::in<bit> frame_valid{this, "frame_valid"};            // start a frame: a new tag
  hls::out<bit> frame_ready{this, "frame_ready"};           // taken when no item is in flight
  hls::out<bank_request<D>> bank{this, "bank"};
  hls::in<uint<32>> bank_rdata{this, "bank_rdata"};
  hls::out<tag_type> tag{this, "tag"};
  hls::out<bit> clearing{this, "clearing"};
  hls::out<depth_counts<D>> counts{this, "counts"};

  hls::reg<uint<1>> state{this, "state", depth_phase::clearing};
  hls::reg<index> sweep{this, "sweep", 0_c};
  hls::reg<tag_type> frame_tag{this, "frame_tag", 1_c};
  hls::reg<bit> s1_valid{this, "s1_valid", 0_c};  // read out, its word arriving now
  hls::reg<item_type> s1{this, "s1"};
  hls::reg<bit> s2_valid{this, "s2_valid", 0_c};  // word registered: test and write
  hls::reg<item_type> s2{this, "s2"};
  hls::reg<uint<32>> s2_stored{this, "s2_stored"};
  hls::reg<bit> s2_current{this, "s2_current"};  // its tag was the frame's
  hls::reg<bit> last_write_valid{this, "last_write_valid", 0_c};
  hls::reg<index> last_write_word{this, "last_write_word"};
  hls::reg<uint<32>> last_write_data{this, "last_write_data"};
  hls::reg<std::array<result_type, queue_depth>> queue{this, "queue"};
  hls::reg<uint<3>> head{this, "head", 0_c};
  hls::reg<uint<3>> tail{this, "tail", 0_c};
  hls::reg<uint<3>> outstanding{this, "outstanding", 0_c};  // items read and not yet taken
  hls::reg<depth_counts<D>> count{this, "count"};

  // 16-bit depth: a tag per word in block RAM. It is read with the word and written with it
  // (or by the clear), never both in a cycle, so it needs no read-during-write rule.
  struct no_tag_memory {
    template <class... A>
    explicit no_tag_memory(A&&...) {}
  };
  using tag_memory = std::conditional_t<F::tag_in_word, no_tag_memory, hls::ram<tag_type, Words>>;
  tag_memory tags{this, "tags", hls::memory_kind::block_ram, hls::read_during_write::undefined};

  std::string module_name() const override {
    return "depth_unit_" + F::name() + (Words == gv_depth_buffer<F>::words ? "" : "_w" + std::to_string(Words));
  }
  std::string source_header() const override { return "raster/depth_unit.hpp"; }
  std::string purpose() const override {
    return "depth test of " + std::to_string(P) + " " + std::to_string(F::bits) +
           "-bit depth(s) a bank word: read, compare (GL function), write back; frame tags for a fast clear";
  }
  std::string timing() const override {
    return "pass mask 3 cycles after the item is taken; a word a cycle when nothing is written, one every two cycles "
           "when written; a new frame 1 cycle, a real clear every " +
           std::to_string(F::frames_per_clear) + " frames " + std::to_string(Words) + " cycles";
  }

 protected:
  void behaviour() override {
    const bit testing = hls::name(state == depth_phase::testing, "testing");
    const auto& item = static_cast<const item_type&>(s2);

    // Stage 2: the stored depths (the write of the cycle before if it was to this word).
    const bit forward = hls::name(s2_valid & last_write_valid & (last_write_word == item.word), "forward");
    const auto word = hls::name(hls::select(forward, last_write_data, s2_stored), "stored_word");
    const bit current = hls::name(forward | s2_current, "current");
    const auto stored = stored_depths<F>(word, current, clear_depth);
    std::array<bit, P> pass;
    word_depths<F, D> merged;
    bit any_write = 0_c;
    uint<2> tested = 0_c;
    uint<2> passed = 0_c;
    for (int k = 0; k < P; ++k) {
      const hls::scope s{"pixel", k};
      const auto ks = static_cast<std::size_t>(k);
      const bit tests = hls::name(s2_valid & item.covered[ks], "tests");
      pass[ks] = hls::name(tests & depth_passes(item.depth[ks], stored[ks], func), "pass");
      const bit written = hls::name(pass[ks] & write_enable, "written");
      merged[ks] = hls::name(hls::select(written, item.depth[ks], stored[ks]), "merged");
      any_write = any_write | written;
      tested = hls::wrap<uint<2>>(tested + tests);
      passed = hls::wrap<uint<2>>(passed + pass[ks]);
    }
    const bit write_now = hls::name(any_write, "write_now");
    const auto new_word = hls::name(depth_word<F>(merged, frame_tag), "new_word");

    // Stage 1 takes an item when the bank is free and every item in flight has a result slot.
    const bit room = hls::name(outstanding < hls::constant<queue_depth>{}, "room");
    in.ready = hls::name(testing & !write_now & !frame_valid & room, "ready");
    const bit accept = hls::name(in.fire(), "accept");

    bank_request<D> request;
    hls::when(write_now, [&] {
      request.addr = hls::wrap<uint<19>>(base + item.word);
      request.wdata = new_word;
      request.byte_enable = 15_c;
      request.write = 1_c;
    }).elsewhen(accept, [&] {
      request.addr = hls::wrap<uint<19>>(base + in.data.word);
      request.read = 1_c;
    });
    if constexpr (F::tag_in_word) {
      hls::when(!testing, [&] {
        request.addr = hls::wrap<uint<19>>(base + sweep);
        request.wdata = 0_c;
        request.byte_enable = 15_c;
        request.write = 1_c;
      });
    } else {
      hls::when(accept, [&] { tags.read(in.data.word); });
      hls::when(write_now, [&] { tags.write(item.word, frame_tag); }).elsewhen(!testing, [&] { tags.write(sweep, tag_type(0_c)); });
    }
    bank = request;

    // Stage 1 to 2: the word arrives; whether its tag is the frame's.
    s1_valid.next = accept;
    hls::when(accept, [&] { s1.next = in.data; });
    s2_valid.next = s1_valid;
    s2.next = s1;
    s2_stored.next = bank_rdata;
    if constexpr (F::tag_in_word) {
      s2_current.next = word_tag<F>(bank_rdata) == frame_tag;
    } else {
      s2_current.next = tags.q() == frame_tag;
    }
    last_write_valid.next = write_now;
    last_write_word.next = item.word;
    last_write_data.next = new_word;

    // Results, in order, for the colour write.
    const auto used = hls::name(hls::wrap<uint<3>>(tail - head), "used");
    out.valid = used != 0_c;
    out.data = hls::element(static_cast<const std::array<result_type, queue_depth>&>(queue), hls::bits<1, 0>(head));
    hls::when(s2_valid, [&] {
      auto next = static_cast<const std::array<result_type, queue_depth>&>(queue);
      for (int i = 0; i < queue_depth; ++i) {
        hls::when(hls::bits<1, 0>(tail) == uint<2>(i), [&] {
          next[static_cast<std::size_t>(i)].word = item.word;
          next[static_cast<std::size_t>(i)].pass = pass;
        });
      }
      queue.next = next;
      tail.next = hls::wrap<uint<3>>(tail + 1_c);
    });
    hls::when(out.fire(), [&] { head.next = hls::wrap<uint<3>>(head + 1_c); });
    outstanding.next = hls::wrap<uint<3>>(outstanding + accept - out.fire());

    // Frames and the real clear.
    const bit drained = hls::name(testing & !s1_valid & !s2_valid, "drained");
    frame_ready = drained;
    const bit new_frame = hls::name(frame_valid & drained, "new_frame");
    const bit wrap_tag = hls::name(frame_tag == hls::constant<F::last_tag>{}, "wrap_tag");
    auto c = static_cast<const depth_counts<D>&>(count);
    const bit bank_access = request.read | request.write;
    c.tested = hls::wrap<uint<32>>(c.tested + tested);
    c.passed = hls::wrap<uint<32>>(c.passed + passed);
    c.failed = hls::wrap<uint<32>>(c.failed + hls::wrap<uint<2>>(tested - passed));
    c.accesses = hls::wrap<uint<32>>(c.accesses + bank_access);
    c.forwards = hls::wrap<uint<32>>(c.forwards + forward);
    hls::when(new_frame, [&] {
      c.tested = 0_c;
      c.passed = 0_c;
      c.failed = 0_c;
      c.accesses = 0_c;
      c.forwards = 0_c;
      hls::when(wrap_tag, [&] {
        state.next = depth_phase::clearing;
        sweep.next = 0_c;
        frame_tag.next = 1_c;
        c.clears = hls::wrap<uint<32>>(c.clears + 1_c);
      }).otherwise([&] { frame_tag.next = hls::wrap<tag_type>(frame_tag + 1_c); });
    });
    hls::when(!testing, [&] {
      sweep.next = hls::wrap<index>(sweep + 1_c);
      hls::when(sweep == hls::constant<Words - 1>{}, [&] { state.next = depth_phase::testing; });
    });
    count.next = hls::name_fields(c);
    counts = count;
    tag = frame_tag;
    clearing = !testing;
  }
};

}  // namespace tailor::raster
