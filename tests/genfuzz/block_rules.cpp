// Result types of hls operators for the random-block generator, mirroring docs/hls.md.
#include "tests/genfuzz/block_rules.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "hls/width_rules.hpp"

namespace genfuzz {

namespace rules = hls::rules;

namespace {

constexpr int max_w = hls::max_width;

ty int_of(int w, bool s) { return ty{false, w, 0, s}; }
ty fixed_of(int w, int i, bool s) { return ty{true, w, i, s}; }
ty bit_type() { return int_of(1, false); }

std::optional<ty> checked(ty t) {
  if (t.w < 1 || t.w > max_w) return std::nullopt;
  return t;
}

// An operand of a fixed-point operator seen as fixed (an integer is fixed<W, W>).
ty as_fixed(const ty& t) { return t.fixed ? t : fixed_of(t.w, t.w, t.s); }

// Raw integers of a and b aligned to the larger fraction (hls::detail::aligned).
struct aligned_t {
  int f, wx, wy;
  bool ok;
};
aligned_t aligned(const ty& a, const ty& b) {
  const int f = std::max(a.frac(), b.frac());
  const int wx = a.w + f - a.frac(), wy = b.w + f - b.frac();
  return {f, wx, wy, wx <= max_w && wy <= max_w};
}

}  // namespace

ty const_type(const operand& c) {
  if (c.form == 0) return int_of(rules::bits_for_constant(c.lit), c.lit < 0);
  return c.t;
}

bool resize_ok(const ty& from, const ty& to, int q) {
  if (from.w < 1 || from.w > max_w || to.w < 1 || to.w > max_w) return false;
  const int k = from.frac() - to.frac();
  if (k <= 0) return from.w - k <= max_w;
  const int wr = std::max(from.w, k + 1);
  if (wr > max_w) return false;
  const int kept = wr - k;
  const int wq = q == 0 ? kept : rules::plus_width(kept, from.s, 1, false);
  return wq <= max_w;
}

bool implicit_ok(const ty& from, const ty& to) {
  if (!from.fixed && !to.fixed) return rules::lossless(from.w, from.s, to.w, to.s);
  if (from.fixed && !to.fixed) return false;
  // hls::rules::fixed_lossless (fixed.hpp), an integer being fixed<W, W>.
  const ty f = as_fixed(from);
  if (f.s && !to.s) return false;
  return to.frac() >= f.frac() && to.i >= f.i + ((to.s && !f.s) ? 1 : 0);
}

std::optional<ty> result_type(const stmt& s, const std::vector<ty>& t) {
  auto n = t.size();
  auto all_int = [&] {
    for (const auto& x : t)
      if (x.fixed) return false;
    return true;
  };
  auto any_fixed = [&] {
    for (const auto& x : t)
      if (x.fixed) return true;
    return false;
  };
  auto value_count = [&] {
    int k = 0;
    for (const auto& a : s.a) k += a.is_const() ? 0 : 1;
    return k;
  };
  if (s.o != op::read && s.o != op::zero && value_count() == 0) return std::nullopt;
  switch (s.o) {
    case op::read:
    case op::zero: return s.target;
    case op::add:
    case op::sub:
    case op::mul:
    case op::band:
    case op::bor:
    case op::bxor: {
      if (n != 2 || !all_int()) return std::nullopt;
      const auto& a = t[0];
      const auto& b = t[1];
      if (s.o == op::add) return checked(int_of(rules::plus_width(a.w, a.s, b.w, b.s), a.s || b.s));
      if (s.o == op::sub) return checked(int_of(rules::minus_width(a.w, a.s, b.w, b.s), true));
      if (s.o == op::mul) return checked(int_of(a.w + b.w, a.s || b.s));
      return checked(int_of(rules::logic_width(a.w, a.s, b.w, b.s), a.s || b.s));
    }
    case op::neg:
      if (n != 1 || !all_int()) return std::nullopt;
      return checked(int_of(t[0].w + 1, true));
    case op::bnot:
      if (n != 1 || !all_int()) return std::nullopt;
      return t[0];
    case op::shl_c:
    case op::shr_c:
      if (n != 1 || !all_int() || s.p0 < 0) return std::nullopt;
      return t[0];
    case op::shl_v:
    case op::shr_v:
      if (n != 2 || !all_int() || t[1].s || s.a[0].is_const() || s.a[1].is_const()) return std::nullopt;
      return t[0];
    case op::eq:
    case op::ne:
    case op::lt:
    case op::le:
    case op::gt:
    case op::ge:
      if (n != 2 || !all_int()) return std::nullopt;
      return bit_type();
    case op::select: {
      if (n != 3 || !all_int() || s.a[0].is_const() || !t[0].is_bit()) return std::nullopt;
      if (s.a[1].is_const() && s.a[2].is_const()) return std::nullopt;
      return checked(int_of(rules::logic_width(t[1].w, t[1].s, t[2].w, t[2].s), t[1].s || t[2].s));
    }
    case op::slice:
      if (n != 1 || !all_int() || !(0 <= s.p1 && s.p1 <= s.p0 && s.p0 < t[0].w)) return std::nullopt;
      return int_of(static_cast<int>(s.p0 - s.p1 + 1), false);
    case op::bit:
    case op::index:
      if (n != 1 || !all_int() || !(0 <= s.p0 && s.p0 < t[0].w)) return std::nullopt;
      return bit_type();
    case op::cat: {
      if (n < 2 || !all_int()) return std::nullopt;
      int w = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (s.a[k].is_const() && s.a[k].form == 0) return std::nullopt;  // cat takes integers only
        w += t[k].w;
      }
      return checked(int_of(w, false));
    }
    case op::rand_:
    case op::ror:
    case op::rxor:
      if (n != 1 || !all_int()) return std::nullopt;
      return bit_type();
    case op::as_signed:
    case op::as_unsigned:
      if (n != 1 || !all_int()) return std::nullopt;
      return int_of(t[0].w, s.o == op::as_signed);
    case op::wrap:
    case op::saturate:
      if (n != 1 || s.target.fixed || !resize_ok(t[0], s.target, 0)) return std::nullopt;
      return s.target;
    case op::resize:
      if (n != 1 || !resize_ok(t[0], s.target, s.q)) return std::nullopt;
      return s.target;
    case op::to_fixed:
      if (n != 1 || t[0].fixed) return std::nullopt;
      return fixed_of(t[0].w, s.target.i, t[0].s);
    case op::raw:
      if (n != 1 || !t[0].fixed) return std::nullopt;
      return int_of(t[0].w, t[0].s);
    case op::fadd:
    case op::fsub:
    case op::fmul: {
      if (n != 2 || !any_fixed()) return std::nullopt;
      const ty a = as_fixed(t[0]), b = as_fixed(t[1]);
      if (s.o == op::fmul) {
        const int w = a.w + b.w;
        return checked(fixed_of(w, w - (a.frac() + b.frac()), a.s || b.s));
      }
      const auto al = aligned(a, b);
      if (!al.ok) return std::nullopt;
      const int w = s.o == op::fadd ? rules::plus_width(al.wx, a.s, al.wy, b.s) : rules::minus_width(al.wx, a.s, al.wy, b.s);
      return checked(fixed_of(w, w - al.f, s.o == op::fadd ? (a.s || b.s) : true));
    }
    case op::fneg:
      if (n != 1 || !t[0].fixed) return std::nullopt;
      return checked(fixed_of(t[0].w + 1, t[0].w + 1 - t[0].frac(), true));
    case op::fselect: {
      if (n != 3 || s.a[0].is_const() || !t[0].is_bit() || s.a[1].is_const() || s.a[2].is_const()) return std::nullopt;
      if (!t[1].fixed && !t[2].fixed) return std::nullopt;
      const ty a = as_fixed(t[1]), b = as_fixed(t[2]);
      const auto al = aligned(a, b);
      if (!al.ok) return std::nullopt;
      const int w = rules::logic_width(al.wx, a.s, al.wy, b.s);
      return checked(fixed_of(w, w - al.f, a.s || b.s));
    }
    case op::fcmp: {
      if (n != 2 || !any_fixed() || s.p0 < 0 || s.p0 > 5) return std::nullopt;
      const auto al = aligned(as_fixed(t[0]), as_fixed(t[1]));
      if (!al.ok) return std::nullopt;
      return bit_type();
    }
    case op::fshl:
    case op::fshr:
      if (n != 1 || !t[0].fixed || s.p0 < 0) return std::nullopt;
      return t[0];
    case op::land:
    case op::lor:
      if (n != 2 || !t[0].is_bit() || !t[1].is_bit() || s.a[0].is_const() || s.a[1].is_const()) return std::nullopt;
      return bit_type();
    case op::lnot:
      if (n != 1 || !t[0].is_bit()) return std::nullopt;
      return bit_type();
    case op::bit_at:
      if (n != 2 || !all_int() || t[1].s || s.a[0].is_const() || s.a[1].is_const()) return std::nullopt;
      return bit_type();
    case op::count_: break;
  }
  return std::nullopt;
}

std::string type_text(const ty& t) {
  if (t.fixed) return fmt::format("{}fixed<{}, {}>", t.s ? "s" : "u", t.w, t.i);
  return fmt::format("{}int<{}>", t.s ? "s" : "u", t.w);
}

std::string value_type_text(const ty& t) { return "hls::" + type_text(t); }

}  // namespace genfuzz
