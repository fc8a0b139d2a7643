// Test streams for the texture sampler: a random texture bank, textures placed in it, random
// and span-like sample requests, and a driver that runs the sampler's cycle model on them
// with a bank that answers each read the cycle after, under random bubbles and back-pressure.
#pragma once

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "raster/texel_filter.hpp"

namespace tailor::test {

using raster::texel_format;
using raster::texture_descriptor;

inline constexpr std::size_t texture_bank_words = std::size_t{1} << raster::texture_word_bits;

// Random words with RGB555's spare bits zero (RGBA8888 reads every bit anyway).
inline std::vector<std::uint32_t> random_bank(std::mt19937_64& rng) {
  std::vector<std::uint32_t> bank(texture_bank_words);
  for (auto& w : bank) w = static_cast<std::uint32_t>(rng());
  return bank;
}

// Bank word w of a bank image, as sample_texel() reads it.
struct bank_reader {
  const std::vector<std::uint32_t>* bank;
  hls::uint<32> operator()(const hls::uint<raster::texture_word_bits>& w) const {
    return hls::uint<32>((*bank)[static_cast<std::size_t>(w.to_uint64())]);
  }
};

// Textures of random sides (1 to 1024, at most 2^16 words each) one after another from word
// 0x100, with random addressing and filter.
template <texel_format Fmt>
std::vector<texture_descriptor<hls::value_domain>> random_textures(std::mt19937_64& rng, int count) {
  std::vector<texture_descriptor<hls::value_domain>> out;
  std::uint64_t next = 0x100 + rng() % 7;
  for (int i = 0; i < count; ++i) {
    int lw = static_cast<int>(rng() % 11), lh = static_cast<int>(rng() % 11);
    while (lw + lh > 16 + (Fmt == texel_format::rgb555)) (rng() & 1) ? --lw : --lh;
    texture_descriptor<hls::value_domain> t{};
    t.base = hls::uint<19>(next);
    t.log2_width = hls::uint<4>(lw);
    t.log2_height = hls::uint<4>(lh);
    t.clamp_u = hls::uint<1>(rng() & 1);
    t.clamp_v = hls::uint<1>(rng() & 1);
    t.bilinear = hls::uint<1>(rng() % 4 != 0);
    // GL_CLAMP's border colour on every other texture's clamped axes (no draw from rng, so the
    // streams are the same as before it was there).
    t.border_u = hls::uint<1>(i & 1);
    t.border_v = hls::uint<1>((i >> 1) & 1);
    const std::uint64_t texels = std::uint64_t{1} << (lw + lh);
    next += (Fmt == texel_format::rgb555 ? (texels + 1) / 2 : texels) + rng() % 5;
    out.push_back(t);
  }
  return out;
}

// A coordinate of `raw` / 2^F texels, saturated to the format's range.
template <int I, int F>
raster::texel_coordinate<I, F, hls::value_domain> coordinate(std::int64_t raw) {
  return raster::texel_coordinate<I, F, hls::value_domain>::from_raw_int(hls::saturate<hls::sint<1 + I + F>>(hls::sint<64>(raw)));
}

template <int I, int F>
using request_list = std::vector<raster::sample_request<I, F, hls::value_domain>>;

// Any coordinate in range, on any of the textures.
template <int I, int F>
request_list<I, F> random_requests(std::mt19937_64& rng, const std::vector<texture_descriptor<hls::value_domain>>& textures,
                                   std::size_t count) {
  request_list<I, F> out(count);
  const std::int64_t span = std::int64_t{1} << (I + F);
  for (auto& r : out) {
    r.texture = textures[rng() % textures.size()];
    // Half of them near the texture (edges, wrap-around), half anywhere.
    const std::int64_t near_u = (std::int64_t{1} << (r.texture.log2_width.to_uint64() + F)) + (1 << F);
    const std::int64_t near_v = (std::int64_t{1} << (r.texture.log2_height.to_uint64() + F)) + (1 << F);
    const bool near = rng() & 1;
    const std::int64_t u = near ? static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * near_u)) - near_u / 2
                                : static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * span)) - span;
    const std::int64_t v = near ? static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * near_v)) - near_v / 2
                                : static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * span)) - span;
    r.u = coordinate<I, F>(u);
    r.v = coordinate<I, F>(v);
  }
  return out;
}

// Spans: runs of 8 to 63 neighbouring samples, each a small random step from the one before.
template <int I, int F>
request_list<I, F> span_requests(std::mt19937_64& rng, const std::vector<texture_descriptor<hls::value_domain>>& textures,
                                 std::size_t spans) {
  request_list<I, F> out;
  const std::int64_t span = std::int64_t{1} << (I + F);
  for (std::size_t s = 0; s < spans; ++s) {
    const auto t = textures[rng() % textures.size()];
    double u = static_cast<double>(rng() % static_cast<std::uint64_t>(2 * span)) - static_cast<double>(span) / 2;
    double v = static_cast<double>(rng() % static_cast<std::uint64_t>(2 * span)) - static_cast<double>(span) / 2;
    if (rng() & 1) {  // on the texture
      u = static_cast<double>(rng() % (std::uint64_t{1} << (t.log2_width.to_uint64() + F)));
      v = static_cast<double>(rng() % (std::uint64_t{1} << (t.log2_height.to_uint64() + F)));
    }
    const double step = std::ldexp(static_cast<double>(rng() % 1024), F - 9);  // 0 to 2 texels a sample
    const double angle = static_cast<double>(rng() % 6283) / 1000;
    const int length = 8 + static_cast<int>(rng() % 56);
    for (int k = 0; k < length; ++k) {
      raster::sample_request<I, F, hls::value_domain> r{};
      r.texture = t;
      r.u = coordinate<I, F>(std::llround(u + k * step * std::cos(angle)));
      r.v = coordinate<I, F>(std::llround(v + k * step * std::sin(angle)));
      out.push_back(r);
    }
  }
  return out;
}

// A screen rectangle of width x height pixels, textured with `step` texels a pixel at `angle`
// degrees, spans left to right, top to bottom: what a fill unit sends.
template <int I, int F>
request_list<I, F> screen_requests(const texture_descriptor<hls::value_domain>& t, int width, int height, double step,
                                   double angle) {
  request_list<I, F> out;
  const double c = std::cos(angle * M_PI / 180) * step, s = std::sin(angle * M_PI / 180) * step;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      raster::sample_request<I, F, hls::value_domain> r{};
      r.texture = t;
      const double px = x + 0.5, py = y + 0.5;
      r.u = coordinate<I, F>(std::llround(std::ldexp(px * c - py * s, F)));
      r.v = coordinate<I, F>(std::llround(std::ldexp(px * s + py * c, F)));
      out.push_back(r);
    }
  }
  return out;
}

// Runs a sampler's cycle model: requests in, texels out, the bank answering the cycle after.
template <class B>
struct sampler_driver {
  B& block;
  const std::vector<std::uint32_t>& bank;
  std::mt19937_64 rng;
  std::uint64_t cycles = 0;       // since reset
  std::uint64_t busy_cycles = 0;  // of the last run: its first offer to its last texel
  bool read_pending = false;
  std::size_t read_address = 0;
  bool texel_valid = false;  // the last cycle's texel stream
  raster::rgba8<hls::value_domain> texel{};

  sampler_driver(B& b, const std::vector<std::uint32_t>& image, std::uint64_t seed) : block(b), bank(image), rng(seed) {
    for (int k = 0; k < 8; ++k) step(false, nullptr, false, false, true);
    settle();
  }

  // One cycle; returns whether the offered request was taken.
  template <class R>
  bool step(bool offer, const R* r, bool ready, bool invalidate, bool reset = false) {
    block.sample.valid = hls::uint<1>(offer);
    if (r) block.sample.data = *r;
    block.texel.ready = hls::uint<1>(ready);
    block.invalidate = hls::uint<1>(invalidate);
    // Between reads the data lines hold anything: the sampler must not look.
    block.bank_rdata = hls::uint<32>(read_pending ? bank[read_address] : static_cast<std::uint32_t>(rng()));
    block.tick();
    const bool taken = offer && static_cast<bool>(block.sample.ready);
    const auto& request = static_cast<const raster::bank_request<hls::value_domain>&>(block.bank);
    read_pending = static_cast<bool>(request.read);
    read_address = static_cast<std::size_t>(request.addr.to_uint64());
    texel_valid = static_cast<bool>(block.texel.valid);
    texel = block.texel.data;
    block.commit(reset);
    ++cycles;
    return taken;
  }
  bool step(bool offer, std::nullptr_t, bool ready, bool invalidate, bool reset = false) {
    return step<typename B::request>(offer, nullptr, ready, invalidate, reset);
  }

  void settle() {
    for (int k = 0; k < 100000 && !static_cast<bool>(block.idle); ++k) step(false, nullptr, true, false);
    if (!static_cast<bool>(block.idle)) throw std::runtime_error("texture sampler: not idle after 100000 cycles");
  }
  void invalidate() {
    step(false, nullptr, true, true);
    settle();
  }

  // Every request in order, offered with probability `valid` a cycle, texels taken with `ready`,
  // and an invalidate with probability `invalidate` a cycle (at any moment: the bank is unchanged).
  template <int I, int F>
  std::vector<raster::rgba8<hls::value_domain>> run(const request_list<I, F>& requests, double valid, double ready,
                                                    double invalidate = 0) {
    std::vector<raster::rgba8<hls::value_domain>> out;
    std::uniform_real_distribution<double> p(0, 1);
    std::size_t next = 0;
    bool offered = false;
    const std::uint64_t start = cycles, limit = cycles + 200 * requests.size() + 10000;
    while (out.size() < requests.size()) {
      if (cycles > limit) throw std::runtime_error("texture sampler: the stream did not finish");
      offered = offered || (next < requests.size() && p(rng) < valid);
      const bool take = p(rng) < ready;
      const auto* r = next < requests.size() ? &requests[next] : nullptr;
      if (step(offered, r, take, p(rng) < invalidate)) {
        ++next;
        offered = false;
      }
      if (take && texel_valid) out.push_back(texel);
    }
    busy_cycles = cycles - start;
    return out;
  }
};

}  // namespace tailor::test
