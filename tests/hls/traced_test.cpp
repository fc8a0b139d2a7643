// The traced domain and the netlist interpreter against the value domain, on every operator.
#include <gtest/gtest.h>

#include <random>

#include "hls/hls.hpp"
#include "hls/interpreter.hpp"
#include "tests/support/op_zoo.hpp"

namespace {

using hls::u128;

template <class Tuple>
std::vector<u128> bits_of(const Tuple& t) {
  std::vector<u128> out;
  std::apply([&](const auto&... e) { (out.push_back(e.to_bits()), ...); }, t);
  return out;
}

// A module with inputs a, b and one output per operator of all_ops.
template <int W1, bool S1, int W2, bool S2>
hls::net::design traced_ops() {
  hls::net::design d;
  hls::net::module m;
  m.name = "ops";
  {
    hls::net::builder b(m);
    const auto ia = b.source(hls::net::op::input, W1, S1, 0, 0, "a");
    const auto ib = b.source(hls::net::op::input, W2, S2, 0, 0, "b");
    m.inputs.push_back({"a", W1, S1, "", ia});
    m.inputs.push_back({"b", W2, S2, "", ib});
    const auto x = hls::int_t<W1, S1, hls::traced_domain>::from_node(ia);
    const auto y = hls::int_t<W2, S2, hls::traced_domain>::from_node(ib);
    const auto results = tailor::test::all_ops(x, y);
    int k = 0;
    std::apply([&](const auto&... e) {
      ((m.outputs.push_back({"r" + std::to_string(k++), e.width, e.is_signed, "", e.node()})), ...);
    }, results);
  }
  d.modules.push_back(std::move(m));
  return d;
}

template <int W1, bool S1, int W2, bool S2>
void compare(bool exhaustive, int samples = 3000) {
  const auto d = traced_ops<W1, S1, W2, S2>();
  hls::net::interpreter interp(d);
  std::mt19937_64 rng(W1 * 7 + W2);
  int failures = 0;
  auto one = [&](u128 abits, u128 bbits) {
    const auto x = hls::int_t<W1, S1>::from_bits(abits);
    const auto y = hls::int_t<W2, S2>::from_bits(bbits);
    const auto want = bits_of(tailor::test::all_ops(x, y));
    interp.set_input(0, x.to_bits());
    interp.set_input(1, y.to_bits());
    interp.eval();
    ASSERT_EQ(want.size(), d.top().outputs.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (interp.output(i) != want[i] && failures++ < 5) {
        ADD_FAILURE() << "operator #" << i << " widths " << W1 << "," << W2 << " a=" << static_cast<std::uint64_t>(abits)
                      << " b=" << static_cast<std::uint64_t>(bbits) << ": interpreter "
                      << static_cast<std::uint64_t>(interp.output(i)) << ", value domain "
                      << static_cast<std::uint64_t>(want[i]);
      }
    }
  };
  if (exhaustive) {
    for (u128 a = 0; a < (u128{1} << W1); ++a)
      for (u128 b = 0; b < (u128{1} << W2); ++b) one(a, b);
  } else {
    for (int i = 0; i < samples; ++i) one((static_cast<u128>(rng()) << 64) | rng(), (static_cast<u128>(rng()) << 64) | rng());
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace

TEST(Traced, ExhaustiveSmallWidths) {
  compare<1, false, 1, false>(true);
  compare<1, true, 3, false>(true);
  compare<3, true, 5, true>(true);
  compare<5, false, 8, true>(true);
  compare<8, true, 8, false>(true);
  compare<8, false, 8, false>(true);
  compare<7, true, 2, true>(true);
}

TEST(Traced, RandomWideWidths) {
  compare<33, true, 31, false>(false);
  compare<64, false, 64, false>(false);
  compare<64, true, 64, true>(false);
  compare<65, true, 40, false>(false);
  compare<100, false, 28, false>(false);
  compare<128, false, 128, false>(false);
  compare<127, true, 128, true>(false);
}

TEST(Traced, IfOnTracedValueIsRejectedAtCompileTime) {
  // The conversion to bool exists only to give a readable static_assert; it is never callable.
  using T = hls::uint<1, hls::traced_domain>;
  static_assert(!std::is_convertible_v<T, bool>);
  static_assert(std::is_constructible_v<bool, hls::uint<1>>);  // the value domain tests as a condition
}
