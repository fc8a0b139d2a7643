// The C++ source of a random design: one block template per block, registered with the runner.
#include <fmt/format.h>

#include "tests/genfuzz/block_gen.hpp"
#include "tests/genfuzz/block_rules.hpp"

namespace genfuzz {

const char* op_text(op o) {
  static const char* names[] = {"read", "zero", "add", "sub", "mul", "and", "or", "xor", "neg", "not", "shl_c",
                                "shr_c", "shl_v", "shr_v", "eq", "ne", "lt", "le", "gt", "ge", "select",
                                "slice", "bit", "index", "cat", "and_reduce", "or_reduce", "xor_reduce",
                                "as_signed", "as_unsigned", "wrap", "saturate", "resize", "to_fixed", "raw",
                                "fixed_add", "fixed_sub", "fixed_mul", "fixed_neg", "fixed_select",
                                "fixed_compare", "fixed_shl", "fixed_shr", "land", "lor", "lnot", "bit_at"};
  const auto k = static_cast<std::size_t>(o);
  return k < sizeof(names) / sizeof(names[0]) ? names[k] : "?";
}

namespace {

const char* quant_text[] = {"hls::quant::truncate", "hls::quant::round_half_up", "hls::quant::round_even"};
const char* overflow_text[] = {"hls::overflow::wrap", "hls::overflow::saturate"};
const char* relation_text[] = {"==", "!=", "<", "<=", ">", ">="};

// A C++ string literal of any bytes (octal escapes: a hex escape would swallow what follows).
std::string cstr(const std::string& s) {
  std::string r = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      r += '\\';
      r += static_cast<char>(c);
    } else if (c < 0x20 || c >= 0x7f) {
      r += fmt::format("\\{:03o}", c);
    } else {
      r += static_cast<char>(c);
    }
  }
  return r + "\"";
}

std::string u128_text(u128 v) {
  return fmt::format("genfuzz::u128_of(0x{:x}u, 0x{:x}u)", static_cast<std::uint64_t>(v >> 64), static_cast<std::uint64_t>(v));
}

u128 mask(int w) { return w >= 128 ? ~static_cast<u128>(0) : (static_cast<u128>(1) << w) - 1; }

// A value-domain constant of type t from its bits.
std::string value_literal(const ty& t, u128 bits) {
  const ty raw{false, t.w, 0, t.s};
  const std::string i = fmt::format("{}::from_bits({})", value_type_text(raw), u128_text(bits & mask(t.w)));
  if (!t.fixed) return i;
  return fmt::format("{}::from_raw_int({})", value_type_text(t), i);
}

class writer {
 public:
  writer(const design& d, const block& b) : d_(d), b_(b) {}

  std::string run() {
    std::string s = fmt::format("template <class D>\nstruct {} : hls::block<D> {{\n  HLS_BLOCK_TYPES(D);\n", b_.tmpl);
    for (const auto& o : b_.objects) s += member(o);
    s += fmt::format("\n  std::string module_name() const override {{ return {}; }}\n", cstr(b_.module_name));
    std::string contents;
    for (const auto& o : b_.objects) {
      if (!o.alive || o.kind != ok::ram || o.init.empty()) continue;
      contents += fmt::format("    {}.set_contents({{", o.cxx);
      const int per = std::max(1, o.count);
      for (std::size_t w = 0; w + static_cast<std::size_t>(per) <= o.init.size(); w += static_cast<std::size_t>(per)) {
        contents += w ? ", " : "";
        if (o.count) {
          contents += fmt::format("std::array<{}, {}>{{", value_type_text(o.t), o.count);
          for (int e = 0; e < o.count; ++e) contents += (e ? ", " : "") + value_literal(o.t, o.init[w + static_cast<std::size_t>(e)]);
          contents += "}";
        } else {
          contents += value_literal(o.t, o.init[w]);
        }
      }
      contents += "});\n";
    }
    if (!contents.empty()) s += fmt::format("  {}() {{\n{}  }}\n", b_.tmpl, contents);
    s += "\n protected:\n  void behaviour() override {\n";
    s += body(b_.body, 2);
    s += "  }\n};\n";
    return s;
  }

 private:
  std::string elem_type(const object& o) const {
    return o.count ? fmt::format("std::array<{}, {}>", type_text(o.t), o.count) : type_text(o.t);
  }
  std::string member(const object& o) const {
    if (!o.alive) return "";
    switch (o.kind) {
      case ok::in:
      case ok::out:
        if (o.parent >= 0) return "";
        return fmt::format("  hls::{}<{}> {}{{this, {}}};\n", o.kind == ok::in ? "in" : "out", elem_type(o), o.cxx, cstr(o.hname));
      case ok::stream_in:
      case ok::stream_out:
        return fmt::format("  hls::{}<{}> {}{{this, {}}};\n", o.kind == ok::stream_in ? "stream_in" : "stream_out",
                           type_text(o.t), o.cxx, cstr(o.hname));
      case ok::reg: {
        std::string init;
        if (o.count) {
          init = fmt::format("std::array<{}, {}>{{", value_type_text(o.t), o.count);
          for (int e = 0; e < o.count; ++e) init += (e ? ", " : "") + value_literal(o.t, o.init[static_cast<std::size_t>(e)]);
          init += "}";
        } else {
          init = value_literal(o.t, o.init.empty() ? 0 : o.init[0]);
        }
        return fmt::format("  hls::reg<{}> {}{{this, {}, {}}};\n", elem_type(o), o.cxx, cstr(o.hname), init);
      }
      case ok::ram:
        return fmt::format("  hls::ram<{}, {}> {}{{this, {}, hls::memory_kind::{}, hls::read_during_write::{}}};\n",
                           elem_type(o), o.depth, o.cxx, cstr(o.hname), o.ram_kind ? "spram" : "block_ram",
                           o.rule == 0 ? "read_first" : (o.rule == 1 ? "write_first" : "undefined"));
      case ok::pipeline: return fmt::format("  hls::pipeline<D> {}{{this, {}, {}}};\n", o.cxx, cstr(o.hname), o.stages);
      case ok::child:
        return fmt::format("  hls::instance<{}<D>> {}{{this, {}}};\n", d_.blocks[static_cast<std::size_t>(o.block)].tmpl, o.cxx,
                           cstr(o.hname));
      default: return "";
    }
  }

  const ty& vt(int v) const { return b_.values[static_cast<std::size_t>(v)]; }
  ty type_of(const operand& a) const { return a.is_const() ? const_type(a) : vt(a.v); }

  std::string opnd(const operand& a) const {
    if (!a.is_const()) return fmt::format("v{}", a.v);
    if (a.form == 0) return a.lit < 0 ? fmt::format("(-{}_c)", -a.lit) : fmt::format("{}_c", a.lit);
    if (a.form == 1) return fmt::format("{}({}LL)", type_text(a.t), a.lit);
    return value_literal(a.t, a.bits);
  }

  // The text that gives operand `a` the type `to`: itself when the conversion is implicit,
  // else through resize (or wrap/saturate), with the statement's policy.
  std::string convert(const operand& a, const ty& to, int q, int ov) const {
    const ty from = type_of(a);
    const std::string x = opnd(a);
    if (from == to || implicit_ok(from, to)) return x;
    const std::string tt = type_text(to);
    if (!from.fixed && !to.fixed) return fmt::format("hls::{}<{}>({})", ov ? "saturate" : "wrap", tt, x);
    if (resize_ok(from, to, q)) return fmt::format("hls::resize<{}, {}, {}>({})", tt, quant_text[q], overflow_text[ov], x);
    const std::string raw = from.fixed ? x + ".raw_int()" : x;
    if (!to.fixed) return fmt::format("hls::wrap<{}>({})", tt, raw);
    return fmt::format("{}::from_raw_int(hls::wrap<{}>({}))", tt, type_text(ty{false, to.w, 0, to.s}), raw);
  }

  std::string access(int obj, int elem, int sub) const {
    const object& o = b_.objects[static_cast<std::size_t>(obj)];
    std::string s = o.cxx;
    if (sub == 1) s += ".next";
    if (sub == 2) s += ".q()";
    if (elem >= 0) s += fmt::format("[{}]", elem);
    return s;
  }

  std::string expr(const stmt& s) const {
    auto A = [&](std::size_t k) { return opnd(s.a[k]); };
    const std::string tt = type_text(s.target);
    switch (s.o) {
      case op::read: return access(s.obj, s.elem, static_cast<int>(s.p0));
      case op::zero: return tt + "{}";
      case op::add: return A(0) + " + " + A(1);
      case op::sub: return A(0) + " - " + A(1);
      case op::mul: return A(0) + " * " + A(1);
      case op::band: return A(0) + " & " + A(1);
      case op::bor: return A(0) + " | " + A(1);
      case op::bxor: return A(0) + " ^ " + A(1);
      case op::neg: return "-" + A(0);
      case op::bnot: return "~" + A(0);
      case op::shl_c: return fmt::format("{} << {}{}", A(0), s.p0, s.p1 ? "_c" : "");
      case op::shr_c: return fmt::format("{} >> {}{}", A(0), s.p0, s.p1 ? "_c" : "");
      case op::shl_v: return A(0) + " << " + A(1);
      case op::shr_v: return A(0) + " >> " + A(1);
      case op::eq: return A(0) + " == " + A(1);
      case op::ne: return A(0) + " != " + A(1);
      case op::lt: return A(0) + " < " + A(1);
      case op::le: return A(0) + " <= " + A(1);
      case op::gt: return A(0) + " > " + A(1);
      case op::ge: return A(0) + " >= " + A(1);
      case op::select:
      case op::fselect: return fmt::format("hls::select({}, {}, {})", A(0), A(1), A(2));
      case op::slice: return fmt::format("hls::bits<{}, {}>({})", s.p0, s.p1, A(0));
      case op::bit: return fmt::format("hls::bit<{}>({})", s.p0, A(0));
      case op::index: return fmt::format("{}[{}]", A(0), s.p0);
      case op::cat: {
        std::string r = "hls::cat(";
        for (std::size_t k = 0; k < s.a.size(); ++k) r += (k ? ", " : "") + A(k);
        return r + ")";
      }
      case op::rand_: return "hls::and_reduce(" + A(0) + ")";
      case op::ror: return "hls::or_reduce(" + A(0) + ")";
      case op::rxor: return "hls::xor_reduce(" + A(0) + ")";
      case op::as_signed: return "hls::as_signed(" + A(0) + ")";
      case op::as_unsigned: return "hls::as_unsigned(" + A(0) + ")";
      case op::wrap: return fmt::format("hls::wrap<{}>({})", tt, A(0));
      case op::saturate: return fmt::format("hls::saturate<{}>({})", tt, A(0));
      case op::resize: return fmt::format("hls::resize<{}, {}, {}>({})", tt, quant_text[s.q], overflow_text[s.ov], A(0));
      case op::to_fixed: return fmt::format("{}::from_raw_int({})", type_text(ty{true, vt(s.a[0].v).w, s.target.i, vt(s.a[0].v).s}), A(0));
      case op::raw: return A(0) + ".raw_int()";
      case op::fadd: return A(0) + " + " + A(1);
      case op::fsub: return A(0) + " - " + A(1);
      case op::fmul: return A(0) + " * " + A(1);
      case op::fneg: return "-" + A(0);
      case op::fcmp: return fmt::format("{} {} {}", A(0), relation_text[s.p0], A(1));
      case op::fshl: return fmt::format("{} << {}", A(0), s.p0);
      case op::fshr: return fmt::format("{} >> {}", A(0), s.p0);
      case op::land: return A(0) + " && " + A(1);
      case op::lor: return A(0) + " || " + A(1);
      case op::lnot: return "!" + A(0);
      case op::bit_at: return fmt::format("hls::bit_at({}, {})", A(0), A(1));
      case op::count_: break;
    }
    return "?";
  }

  std::string word(const object& m, const std::vector<operand>& args, std::size_t from, int q, int ov) const {
    if (!m.count) return convert(args[from], m.t, q, ov);
    std::string r = fmt::format("std::array<{}, {}>{{", type_text(m.t), m.count);
    for (int e = 0; e < m.count; ++e) r += (e ? ", " : "") + convert(args[from + static_cast<std::size_t>(e)], m.t, q, ov);
    return r + "}";
  }
  static int addr_width(const object& m) {
    int w = 0;
    while ((1LL << w) < m.depth) ++w;
    return w;
  }

  std::string body(const std::vector<stmt>& list, int indent) const {
    std::string r;
    const std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
    const ty bit{false, 1, 0, false};
    for (const auto& s : list) {
      switch (s.kind) {
        case sk::def: {
          const ty& t = vt(s.id);
          if (s.o == op::read) {
            r += fmt::format("{}const {} v{} = {};\n", pad, type_text(t), s.id, expr(s));
          } else {
            const std::string e = s.name.empty() ? expr(s) : fmt::format("hls::name({}, {})", expr(s), cstr(s.name));
            r += fmt::format("{}const auto v{} = {};\n{}GENFUZZ_IS(v{}, {});\n", pad, s.id, e, pad, s.id, type_text(t));
          }
          break;
        }
        case sk::local: {
          const object& o = b_.objects[static_cast<std::size_t>(s.obj)];
          if (!o.alive) break;
          if (s.has_src) r += fmt::format("{}{} {} = {};\n", pad, type_text(o.t), o.cxx, convert(s.src, o.t, s.q, s.ov));
          else r += fmt::format("{}{} {}{{}};\n", pad, type_text(o.t), o.cxx);
          break;
        }
        case sk::assign: {
          const object& o = b_.objects[static_cast<std::size_t>(s.obj)];
          r += fmt::format("{}{} = {};\n", pad, access(s.obj, s.elem, o.kind == ok::reg ? 1 : 0), convert(s.src, o.t, s.q, s.ov));
          break;
        }
        case sk::when: {
          if (s.form == 1 && s.conds.size() == 2 && s.conds[1] < 0) {
            r += fmt::format("{}hls::when(\n{}    v{}, [&] {{\n{}{}    }},\n{}    [&] {{\n{}{}    }});\n", pad, pad, s.conds[0],
                             body(s.bodies[0], indent + 3), pad, pad, body(s.bodies[1], indent + 3), pad);
            break;
          }
          for (std::size_t k = 0; k < s.conds.size(); ++k) {
            if (k == 0) r += fmt::format("{}hls::when(v{}, [&] {{\n", pad, s.conds[0]);
            else if (s.conds[k] >= 0) r += fmt::format("{}}}).elsewhen(v{}, [&] {{\n", pad, s.conds[k]);
            else r += fmt::format("{}}}).otherwise([&] {{\n", pad);
            r += body(s.bodies[k], indent + 1);
          }
          r += pad + "});\n";
          break;
        }
        case sk::ram_read: {
          const object& m = b_.objects[static_cast<std::size_t>(s.obj)];
          r += fmt::format("{}{}.read({});\n", pad, m.cxx, convert(s.args[0], ty{false, addr_width(m), 0, false}, 0, 0));
          break;
        }
        case sk::ram_write: {
          const object& m = b_.objects[static_cast<std::size_t>(s.obj)];
          r += fmt::format("{}{}.write({}, {});\n", pad, m.cxx, convert(s.args[0], ty{false, addr_width(m), 0, false}, 0, 0),
                           word(m, s.args, 1, s.q, s.ov));
          break;
        }
        case sk::ram_access: {
          const object& m = b_.objects[static_cast<std::size_t>(s.obj)];
          r += fmt::format("{}{}.access({}, {}, {}, {});\n", pad, m.cxx, convert(s.args[0], ty{false, addr_width(m), 0, false}, 0, 0),
                           convert(s.args[1], bit, 0, 0), convert(s.args[2], bit, 0, 0), word(m, s.args, 3, s.q, s.ov));
          break;
        }
        case sk::pipeline: {
          const object& p = b_.objects[static_cast<std::size_t>(s.obj)];
          r += fmt::format("{}auto pr{} = {}.run({}, {}, [&](auto& pp) {{\n", pad, s.obj, p.cxx, convert(s.args[0], bit, 0, 0),
                           convert(s.args[1], bit, 0, 0));
          r += body(s.bodies[0], indent + 1);
          if (s.rets.size() == 1) {
            r += fmt::format("{}  return v{};\n", pad, s.rets[0]);
          } else {
            r += pad + "  return std::tuple{";
            for (std::size_t k = 0; k < s.rets.size(); ++k) r += fmt::format("{}v{}", k ? ", " : "", s.rets[k]);
            r += "};\n";
          }
          r += pad + "});\n";
          r += fmt::format("{}const uint<1> v{} = pr{}.valid;\n", pad, s.ids[0], s.obj);
          r += fmt::format("{}const uint<1> v{} = pr{}.ready;\n", pad, s.ids[1], s.obj);
          for (std::size_t k = 2; k < s.ids.size(); ++k) {
            const std::string data = s.rets.size() == 1 ? fmt::format("pr{}.data", s.obj) : fmt::format("std::get<{}>(pr{}.data)", k - 2, s.obj);
            r += fmt::format("{}const {} v{} = {};\n", pad, type_text(vt(s.ids[k])), s.ids[k], data);
          }
          break;
        }
        case sk::stage: r += pad + "pp.stage();\n"; break;
        case sk::tick: r += fmt::format("{}{}.tick();\n", pad, b_.objects[static_cast<std::size_t>(s.obj)].cxx); break;
        case sk::scope: r += fmt::format("{}hls::scope sc{}{{{}}};\n", pad, s.id, cstr(s.name)); break;
      }
    }
    return r;
  }

  const design& d_;
  const block& b_;
};

}  // namespace

std::string write_source(const design& d, const std::string& ns, const std::string& entry) {
  std::string s = fmt::format(
      "// A random block for fuzzing the generator (genfuzz, seed {}); written by tests/genfuzz/block_write.cpp.\n"
      "// Features: {}\n"
      "#include \"tests/genfuzz/entry.hpp\"\n\nnamespace {} {{\n\nusing namespace hls::literals;\n\n",
      d.seed, d.features, ns);
  for (const auto& b : d.blocks)
    if (b.alive) s += writer(d, b).run() + "\n";
  s += fmt::format("}}  // namespace {}\n\nGENFUZZ_REGISTER({}::{}, {})\n", ns, ns, d.blocks[static_cast<std::size_t>(d.top())].tmpl, cstr(entry));
  return s;
}

}  // namespace genfuzz
