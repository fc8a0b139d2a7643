// The depth test against plain C++: the eight GL functions, the untimed depth buffer and the
// depth unit's cycle model over random pixel streams (repeated words, tag wraps, write mask off).
#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <random>

#include "raster/depth_csim.hpp"
#include "raster/depth_unit.hpp"

namespace {

using namespace tailor::raster;
using V = hls::value_domain;

bool reference_passes(depth_func f, std::uint64_t incoming, std::uint64_t stored) {
  switch (f) {
    case depth_func::never: return false;
    case depth_func::less: return incoming < stored;
    case depth_func::equal: return incoming == stored;
    case depth_func::lequal: return incoming <= stored;
    case depth_func::greater: return incoming > stored;
    case depth_func::notequal: return incoming != stored;
    case depth_func::gequal: return incoming >= stored;
    case depth_func::always: return true;
  }
  return false;
}

constexpr depth_func all_funcs[] = {depth_func::never,   depth_func::less,     depth_func::equal,  depth_func::lequal,
                                    depth_func::greater, depth_func::notequal, depth_func::gequal, depth_func::always};

TEST(DepthTest, EveryFunctionOnEveryPairOfSmallDepths) {
  for (const auto f : all_funcs) {
    for (unsigned a = 0; a < 256; ++a) {
      for (unsigned b = 0; b < 256; ++b) {
        const bool got = static_cast<bool>(depth_passes(hls::uint<8, V>(a), hls::uint<8, V>(b), depth_func_code<V>(f)));
        ASSERT_EQ(got, reference_passes(f, a, b)) << depth_func_name(f) << " " << a << " " << b;
      }
    }
  }
}

TEST(DepthTest, EveryFunctionOnRandom24BitDepths) {
  std::mt19937 rng(5);
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t a = rng() & 0xffffff, b = i % 4 == 0 ? a : rng() & 0xffffff;
    for (const auto f : all_funcs) {
      ASSERT_EQ(static_cast<bool>(depth_passes(hls::uint<24, V>(a), hls::uint<24, V>(b), depth_func_code<V>(f))),
                reference_passes(f, a, b));
    }
  }
}

TEST(DepthTest, GlEnumsMapAndOthersAreRefused) {
  EXPECT_EQ(depth_func_from_gl(0x0200), depth_func::never);
  EXPECT_EQ(depth_func_from_gl(0x0203), depth_func::lequal);
  EXPECT_EQ(depth_func_from_gl(0x0207), depth_func::always);
  EXPECT_STREQ(depth_func_name(depth_func::notequal), "NOTEQUAL");
  try {
    depth_func_from_gl(0x0208);
    FAIL() << "0x0208 was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0x0208 is not a GL comparison function"), std::string::npos) << e.what();
  }
  EXPECT_THROW(depth_func_from_gl(0x01ff), std::invalid_argument);
}

TEST(DepthTest, WordFormats) {
  // 24-bit: tag in 31:24.
  const word_depths<depth24, V> d24{hls::uint<24, V>(0x123456)};
  EXPECT_EQ(depth_word<depth24>(d24, hls::uint<8, V>(0xab)).to_uint64(), 0xab123456u);
  EXPECT_EQ(word_tag<depth24>(hls::uint<32, V>(0xab123456u)).to_uint64(), 0xabu);
  // 16-bit: the lower x in 15:0.
  const word_depths<depth16, V> d16{hls::uint<16, V>(0x1111), hls::uint<16, V>(0x2222)};
  EXPECT_EQ(depth_word<depth16>(d16, hls::uint<4, V>(3)).to_uint64(), 0x22221111u);
  // A stale word reads as the clear depth.
  const auto stale = stored_depths<depth16>(hls::uint<32, V>(0x22221111u), hls::uint<1, V>(0), hls::uint<16, V>(0xffff));
  EXPECT_EQ(stale[0].to_uint64(), 0xffffu);
  EXPECT_EQ(stale[1].to_uint64(), 0xffffu);
  const auto live = stored_depths<depth16>(hls::uint<32, V>(0x22221111u), hls::uint<1, V>(1), hls::uint<16, V>(0xffff));
  EXPECT_EQ(live[1].to_uint64(), 0x2222u);
  EXPECT_EQ(depth16::frames_per_clear, 15);
  EXPECT_EQ(depth24::frames_per_clear, 255);
}

// The plain software depth buffer: a depth per pixel, cleared each frame.
struct reference_buffer {
  std::vector<std::uint64_t> depth;
  explicit reference_buffer(std::size_t pixels) : depth(pixels, 0) {}
  void clear(std::uint64_t value) { std::fill(depth.begin(), depth.end(), value); }
  bool test(std::size_t pixel, std::uint64_t z, depth_func f, bool write) {
    const bool pass = reference_passes(f, z, depth[pixel]);
    if (pass && write) depth[pixel] = z;
    return pass;
  }
};

// A frame's settings and its pixel stream: words drawn from a few so that they repeat.
struct frame_plan {
  depth_func func;
  bool write;
  std::uint64_t clear;
  struct item {
    std::size_t word;
    std::array<std::uint64_t, 2> depth;
    std::array<bool, 2> covered;
  };
  std::vector<item> items;
};

template <class F>
std::vector<frame_plan> random_frames(int frames, std::size_t words, int items, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const std::uint64_t max_depth = (1ull << F::bits) - 1;
  std::vector<frame_plan> out;
  for (int f = 0; f < frames; ++f) {
    frame_plan p;
    // Mostly the useful functions, every one now and then; the write mask off in a fifth.
    p.func = rng() % 3 == 0 ? all_funcs[rng() % 8] : (rng() % 2 ? depth_func::less : depth_func::lequal);
    p.write = rng() % 5 != 0;
    p.clear = rng() % 2 ? max_depth : rng() & max_depth;
    for (int i = 0; i < items; ++i) {
      frame_plan::item it;
      it.word = rng() % 2 ? rng() % 4 : rng() % words;
      for (int k = 0; k < 2; ++k) {
        it.depth[k] = rng() % 3 == 0 ? max_depth - rng() % 4 : rng() % 16;  // equal depths are common
        it.covered[k] = rng() % 5 != 0;
      }
      if (F::pixels_per_word == 1) it.covered[1] = false;
      p.items.push_back(it);
    }
    out.push_back(p);
  }
  return out;
}

template <class F>
typename depth_csim<F>::depths depths_of(const frame_plan::item& it) {
  typename depth_csim<F>::depths d;
  for (int k = 0; k < F::pixels_per_word; ++k) d[k] = hls::uint<F::bits, V>(it.depth[k]);
  return d;
}

template <class F>
void expect_csim_matches_reference(int frames) {
  constexpr std::size_t words = 32;
  depth_csim<F> sim(words);
  reference_buffer ref(words * F::pixels_per_word);
  long checked = 0;
  for (const auto& p : random_frames<F>(frames, words, 60, 9)) {
    sim.new_frame();
    ref.clear(p.clear);
    for (const auto& it : p.items) {
      typename depth_csim<F>::mask covered{};
      for (int k = 0; k < F::pixels_per_word; ++k) covered[k] = it.covered[k];
      const auto pass = sim.test(it.word, depths_of<F>(it), covered, p.func, p.write, p.clear);
      for (int k = 0; k < F::pixels_per_word; ++k) {
        const bool want = it.covered[k] && ref.test(it.word * F::pixels_per_word + k, it.depth[k], p.func, p.write);
        ASSERT_EQ(pass[k], want) << "frame tag " << sim.tag() << " word " << it.word << " pixel " << k;
        ++checked;
      }
    }
  }
  EXPECT_EQ(sim.clears(), static_cast<std::uint64_t>(frames / F::frames_per_clear));
  EXPECT_GT(checked, 0);
}

TEST(DepthCsim, Depth16MatchesASoftwareBufferAcrossTagWraps) { expect_csim_matches_reference<depth16>(50); }
TEST(DepthCsim, Depth24MatchesASoftwareBufferAcrossTagWraps) { expect_csim_matches_reference<depth24>(600); }
TEST(DepthCsim, Depth16TwoTagBitsWrapEveryThirdFrame) { expect_csim_matches_reference<depth_format<16, 2>>(20); }

TEST(DepthCsim, AWordBeyondTheBufferIsRefused) {
  depth_csim<depth16> sim(8);
  try {
    sim.test(8, {}, {true, true}, depth_func::less, true, 0);
    FAIL() << "word 8 was taken";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("word 8 is beyond the buffer's 8 words"), std::string::npos) << e.what();
  }
}

// The depth unit's cycle model with a bank that answers a read the cycle after, against the
// software buffer: every pass mask, every count.
template <class B>
struct unit_result {
  std::uint64_t cycles = 0, results = 0, wrong = 0, forwards = 0, clears = 0, bank_accesses = 0, count_mismatches = 0;
};

template <class B>
unit_result<B> run_unit(const std::vector<frame_plan>& frames, double ready_probability, std::uint32_t seed,
                        std::uint64_t* busy_cycles = nullptr) {
  using F = typename B::format;
  constexpr int P = F::pixels_per_word;
  constexpr std::uint32_t base = 0x100;
  depth_unit<B, V> u;
  std::vector<std::uint32_t> bank(base + B::words, 0xdeadbeef);  // the bank is not cleared
  reference_buffer ref(static_cast<std::size_t>(B::words) * P);
  std::mt19937 rng(seed);
  unit_result<B> r;
  std::deque<std::array<bool, 2>> expected;  // pass masks of the items taken, in order
  std::uint32_t rdata = 0;
  for (int t = 0; t < 3; ++t) u.commit(true);

  std::size_t frame = 0, next_item = 0;
  bool frame_requested = true;  // the first frame's tag is taken like any other
  std::uint64_t frame_accesses = 0, first_accept = 0, last_result = 0;
  auto set_params = [&](const frame_plan& p) {
    u.func = depth_func_code<V>(p.func);
    u.write_enable = hls::uint<1, V>(p.write);
    u.clear_depth = hls::uint<F::bits, V>(p.clear);
  };
  set_params(frames[0]);
  u.base = hls::uint<19, V>(base);
  const std::uint64_t limit = 200000 + 40ull * B::words * (frames.size() / F::frames_per_clear + 1);
  for (; r.cycles < limit; ++r.cycles) {
    const frame_plan& p = frames[frame];
    const bool offer = !frame_requested && next_item < p.items.size();
    u.frame_valid = hls::uint<1, V>(frame_requested);
    u.in.valid = hls::uint<1, V>(offer);
    if (offer) {
      const auto& it = p.items[next_item];
      depth_item<B, V> item;
      item.word = hls::uint<B::index_bits, V>(it.word);
      for (int k = 0; k < P; ++k) {
        item.depth[k] = hls::uint<F::bits, V>(it.depth[k]);
        item.covered[k] = hls::uint<1, V>(it.covered[k]);
      }
      u.in.data = item;
    }
    const bool ready = std::uniform_real_distribution<>(0, 1)(rng) < ready_probability;
    u.out.ready = hls::uint<1, V>(ready);
    u.bank_rdata = hls::uint<32, V>(rdata);
    u.tick();

    if (static_cast<bool>(u.out.valid) && ready) {
      const auto got = static_cast<depth_result<B, V>>(u.out.data);
      if (expected.empty()) {
        ++r.wrong;
      } else {
        for (int k = 0; k < P; ++k)
          if (static_cast<bool>(got.pass[k]) != expected.front()[k]) ++r.wrong;
        expected.pop_front();
      }
      ++r.results;
      last_result = r.cycles;
    }
    if (offer && static_cast<bool>(u.in.ready)) {
      const auto& it = p.items[next_item++];
      std::array<bool, 2> pass{};
      for (int k = 0; k < P; ++k)
        pass[k] = it.covered[k] && ref.test(it.word * P + k, it.depth[k], p.func, p.write);
      expected.push_back(pass);
      if (first_accept == 0) first_accept = r.cycles;
    }
    const auto req = static_cast<bank_request<V>>(u.bank);
    if (static_cast<bool>(req.read) || static_cast<bool>(req.write)) ++frame_accesses;
    if (static_cast<bool>(req.read)) rdata = bank.at(req.addr.to_uint64());
    if (static_cast<bool>(req.write)) {
      auto& w = bank.at(req.addr.to_uint64());
      for (int b = 0; b < 4; ++b)
        if (req.byte_enable.to_uint64() >> b & 1) w = (w & ~(0xffu << 8 * b)) | (static_cast<std::uint32_t>(req.wdata.to_uint64()) & 0xffu << 8 * b);
    }
    if (frame_requested && static_cast<bool>(u.frame_ready)) {
      // The frame before is done: its counts stand until this edge.
      if (frame > 0 || next_item > 0) {
        const auto c = static_cast<depth_counts<V>>(u.counts);
        std::uint64_t tested = 0;
        for (const auto& it : frames[frame - 1].items) tested += it.covered[0] + (P == 2 ? it.covered[1] : 0);
        if (c.tested.to_uint64() != tested || c.tested.to_uint64() != c.passed.to_uint64() + c.failed.to_uint64()) ++r.count_mismatches;
        if (c.accesses.to_uint64() != frame_accesses) ++r.count_mismatches;
        r.forwards += c.forwards.to_uint64();
      }
      frame_requested = false;
      frame_accesses = 0;
      next_item = 0;
      ref.clear(frames[frame].clear);
    }
    u.commit();
    if (!frame_requested && next_item == p.items.size() && expected.empty()) {
      if (frame + 1 == frames.size()) break;
      frame_requested = true;
      ++frame;
      // The settings change once the unit has drained, which it has when the frame is taken;
      // until then they stay.
    }
    if (!frame_requested && next_item == 0) set_params(frames[frame]);
  }
  r.clears = static_cast<depth_counts<V>>(u.counts).clears.to_uint64();
  r.bank_accesses = frame_accesses;
  if (busy_cycles) *busy_cycles = last_result - first_accept;
  return r;
}

template <class B>
void expect_unit_matches_reference(int frames, int items) {
  using F = typename B::format;
  const auto plan = random_frames<F>(frames, B::words, items, 21);
  const auto r = run_unit<B>(plan, 0.7, 4);
  std::uint64_t total = 0;
  for (const auto& p : plan) total += p.items.size();
  EXPECT_EQ(r.results, total) << "cycles " << r.cycles;
  EXPECT_EQ(r.wrong, 0u);
  EXPECT_EQ(r.count_mismatches, 0u);
  EXPECT_GT(r.forwards, 0u);  // the repeated words met their own writes in flight
  EXPECT_EQ(r.clears, static_cast<std::uint64_t>(frames / F::frames_per_clear));
}

TEST(DepthUnit, Depth16CycleModelMatchesASoftwareBuffer) { expect_unit_matches_reference<depth_buffer<depth16, 64>>(40, 80); }
TEST(DepthUnit, Depth24CycleModelMatchesASoftwareBuffer) { expect_unit_matches_reference<depth_buffer<depth24, 64>>(520, 30); }

// The bank's one access a cycle sets the rate: a word a cycle when nothing is written, one
// every two cycles when every word is.
TEST(DepthUnit, RateIsSetByTheBankAccesses) {
  using B = depth_buffer<depth16, 1024>;
  for (const bool writes : {false, true}) {
    frame_plan p{writes ? depth_func::always : depth_func::never, true, 0xffff, {}};
    for (int i = 0; i < 1000; ++i) p.items.push_back({static_cast<std::size_t>(i), {5, 6}, {true, true}});
    std::uint64_t busy = 0;
    const auto r = run_unit<B>({p, p}, 1.0, 1, &busy);
    EXPECT_EQ(r.wrong, 0u);
    EXPECT_EQ(r.count_mismatches, 0u);
    EXPECT_EQ(r.bank_accesses, writes ? 2000u : 1000u);
    // From the first item taken to the last result of the second frame: two frames' items,
    // each frame draining its two stages and the queue before the next starts.
    const std::uint64_t per_word = writes ? 2 : 1;
    EXPECT_GE(busy, 2 * 1000 * per_word);
    EXPECT_LE(busy, 2 * 1000 * per_word + 20);
  }
}

}  // namespace
