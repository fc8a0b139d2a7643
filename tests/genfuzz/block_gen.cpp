// Generation of random blocks from a seed: interface, state, children and a behaviour of
// random operators, when() nests, memories and pipelines, with names chosen to stress the
// emitter's escaping.
#include "tests/genfuzz/block_gen.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "hls/verilog_names.hpp"
#include "tests/genfuzz/block_rules.hpp"

namespace genfuzz {

int design::top() const {
  for (int k = static_cast<int>(blocks.size()) - 1; k >= 0; --k)
    if (blocks[static_cast<std::size_t>(k)].alive) return k;
  throw std::logic_error("genfuzz: a design without blocks");
}

const std::vector<std::string>& feature_tags() {
  static const std::vector<std::string> tags = {
      "children",        // child instances joined by valid/ready streams
      "shared-child",    // one child template instantiated twice (one module)
      "child-input-when",   // a child's input assigned inside when()
      "child-input-twice",  // a child's input assigned both before and after the child's tick()
      "pipelines",       // hls::pipeline with stages
      "pipeline-when",   // when() inside a pipeline body
      "pipeline-chain",  // a pipeline body reading another pipeline's registered result
      "rams",            // hls::ram (block RAM read-first)
      "ram-write-first", // block RAM, write-first
      "ram-undefined",   // block RAM, read-during-write undefined (reads guarded)
      "spram",           // single-port SPRAM
      "ram-access",      // m.access(...) instead of read()/write()
      "ram-contents",    // set_contents
      "ram-arrays",      // memories of std::array words
      "array-ports",     // ports of std::array
      "array-regs",      // registers of std::array
      "fixed",           // fixed-point values, arithmetic and resize
      "wide",            // widths over 64 bits
      "var-shift",       // shifts by a variable amount
      "shift-by-width",  // shifts by a constant of the width or more (all bits shifted out)
      "compare-128",     // uint<128> compared with a signed value
      "compare-constant-edge",  // an unsigned value compared with 0 or with the all-ones constant
      "typed-constants", // uint<W>(N) and hls::uint<W>::from_bits constants
      "when",            // when/elsewhen/otherwise nests
      "read-back",       // reading outputs, locals and registers' next after assigning them
      "scope",           // hls::scope
      "keyword-names",   // SystemVerilog, C++ and Verilator reserved words as names
      "model-member-names",  // names of members of the Verilated model class (eval, name, ...)
      "clashing-names",  // names that meet after escaping (a.b and a_b, reg and reg_)
      "odd-names",       // empty, digits first, punctuation, non-ASCII, long names
      "module-name-clash",  // different modules whose names meet after escaping
      "module-name-as-signal",  // module names from the same pool as signal names
      "instance-name-as-signal",  // instance names from the same pool as signal names
      "read-only-ram",   // a memory that may have no write (and no contents)
      "unused-name",     // the name _unused (the emitter's lint sink)
  };
  return tags;
}

namespace {

// ---- random numbers (our own distributions: the same blocks on every standard library) ----

class rng {
 public:
  explicit rng(std::uint64_t seed) : g_(seed * 0x9e3779b97f4a7c15ull + 0x1234567) {}
  std::uint64_t next() { return g_(); }
  int range(int lo, int hi) {  // inclusive
    if (hi <= lo) return lo;
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return static_cast<double>(next() >> 11) * 0x1p-53 < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<std::size_t>(range(0, static_cast<int>(v.size()) - 1))];
  }
  u128 bits(int w) {
    u128 v = (static_cast<u128>(next()) << 64) | next();
    return w >= 128 ? v : v & ((static_cast<u128>(1) << w) - 1);
  }

 private:
  std::mt19937_64 g_;
};

// ---- names ----

const std::vector<std::string> plain_names = {"a", "b", "x", "y", "data", "sum", "acc", "count", "state", "q",
                                              "d", "en", "sel", "idx", "tmp", "value", "level", "mode", "hold"};
const std::vector<std::string> keyword_names = {
    "reg", "wire", "logic", "bins", "ref", "final", "module", "input", "output", "begin", "end", "always",
    "assign", "interface", "class", "int", "bit", "byte", "type", "virtual", "this", "new", "default", "case",
    "if", "else", "for", "while", "do", "return", "function", "task", "signed", "unsigned", "and", "or", "not",
    "xor", "event", "string", "table", "time", "real", "edge", "global", "local", "static", "const", "unique",
    "bind", "cell", "config", "design", "library", "instance", "property", "sequence", "cover", "assert",
    "soft", "with", "inside", "dist", "join", "fork", "wait", "force", "initial", "genvar", "generate",
    "parameter", "specify", "tri", "wand", "var", "void", "struct", "union", "enum", "packed", "import",
    "export", "extern", "package", "program", "modport", "clocking", "checker", "let", "rand", "super", "null",
    "integer", "switch", "double", "operator", "delete", "namespace", "template", "typename", "register",
    "volatile", "inline", "auto", "bool", "char", "float", "long", "short", "try", "catch", "throw", "friend",
    "private", "public", "protected", "mutable", "explicit", "goto", "asm", "true", "false", "nullptr",
    "sizeof", "concept", "requires", "co_await", "alignas", "decltype", "xor_eq", "and_eq", "bitand", "compl",
    "vector", "list", "map", "set", "queue", "stack", "NULL", "abort", "iterator", "reference", "uint32_t",
    "sc_in", "sensitive", "clk", "rst"};
// Members of every Verilated model class (Vtop): a port of one of these names is a second
// declaration of the member in the model's C++.
const std::vector<std::string> model_member_names = {"eval", "eval_step", "eval_end_step", "name", "hierName",
                                                     "modelName", "threads", "rootp", "vlSymsp", "contextp",
                                                     "trace", "prepareClone", "atClone", "traceConfig"};
// Pairs that are the same name after escaping, or after a collision suffix.
const std::vector<std::pair<std::string, std::string>> clashing_pairs = {
    {"a.b", "a_b"}, {"reg", "reg_"}, {"x__y", "x_y"}, {"9lives", "n_9lives"}, {"a b", "a_b"},
    {"clk", "clk_"}, {"foo", "foo_2"}, {"p1_x", "p1_x"}, {"in_valid", "in.valid"}, {"bins", "bins_"},
    {"q", "q_"}, {"m_q", "m.q"}, {"_x", "__x"}, {"end", "end_"}};
const std::vector<std::string> odd_names = {"", "_", "__", "1", "$dollar", "a-b", "\xc3\xa9t\xc3\xa9", "_Upper",
                                            "with space", "TOP", "tab\there", "quote\"d", "back\\slash",
                                            "a_very_long_name_that_goes_on_and_on_and_on_for_quite_a_while_"
                                            "indeed_more_than_eighty_characters",
                                            "x_", "unused", "p2_", "v0", "i0", "o0", "l0"};

// ---- the generator of one design ----

struct pending_wire {
  int dst;  // child_in object of the parent
  int src;  // object to read (a parent input or a child_out), or -1: any value
};

class generator {
 public:
  generator(std::uint64_t seed, const options& o) : r_(seed), o_(o) {
    d_.seed = seed;
    std::string f;
    for (const auto& t : feature_tags())
      if (!o.avoid.count(t)) f += (f.empty() ? "" : " ") + t;
    d_.features = f;
  }

  design run() {
    make_block(0);
    return std::move(d_);
  }

 private:
  bool allow(const std::string& tag) const { return !o_.avoid.count(tag); }

  // -- names --
  std::string fresh_name() {
    const int k = r_.range(0, 99);
    if (k < 30 && allow("keyword-names")) return r_.pick(keyword_names);
    if (k < 37 && allow("model-member-names")) return r_.pick(model_member_names);
    if (k < 52 && allow("clashing-names")) {
      const auto& p = r_.pick(clashing_pairs);
      return r_.chance(0.5) ? p.first : p.second;
    }
    if (k < 60 && allow("odd-names")) {
      auto n = r_.pick(odd_names);
      if (n == "unused" && allow("unused-name") && r_.chance(0.5)) n = "_unused";
      return n;
    }
    return r_.pick(plain_names) + (r_.chance(0.3) ? std::to_string(r_.range(0, 3)) : "");
  }
  // Module names: from the same pool; with module-name-clash avoided, distinct after escaping.
  std::string module_name_for(int index) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      std::string n = fresh_name();
      // A prefix no signal name has.
      if (!allow("module-name-as-signal")) n = fmt::format("m{}_{}", index, n);
      if (allow("module-name-clash")) return n;
      const std::string legal = hls::net::legal_name(n);
      if (!legal_modules_.count(legal) && !n.empty()) {
        legal_modules_.insert(legal);
        return n;
      }
    }
    return fmt::format("genfuzz_module_{}", index);
  }

  // -- types --
  int width() {
    const int k = r_.range(0, 99);
    if (k < 45) return r_.range(1, 16);
    if (k < 75 || !allow("wide")) return r_.range(1, allow("wide") ? 64 : 64);
    return r_.range(65, 128);
  }
  ty int_type() { return ty{false, width(), 0, r_.chance(0.5)}; }
  ty any_type() {
    if (allow("fixed") && r_.chance(0.15)) {
      const int w = std::min(width(), 60);
      return ty{true, w, r_.range(-3, w + 3), r_.chance(0.5)};
    }
    return int_type();
  }
  u128 random_bits(const ty& t) {
    const int k = r_.range(0, 9);
    u128 v = r_.bits(t.w);
    if (k == 0) v = 0;
    if (k == 1) v = r_.bits(t.w) & 7;
    if (k == 2) v = t.w >= 128 ? ~static_cast<u128>(0) : (static_cast<u128>(1) << t.w) - 1;
    return v;
  }

  // -- the block under construction --
  struct state {
    block b;
    std::vector<std::set<int>> vtaint;  // combinational sources of each value
    std::vector<std::set<int>> otaint;  // of each object's current driver (outputs, locals, child inputs, next)
    std::vector<bool> from_pipe;        // per value: made from a pipeline's registered result
    std::vector<std::vector<int>> visible;  // value ids by scope level
    std::vector<std::set<int>> conds;       // taint of the enclosing when() conditions
    std::vector<std::vector<stmt>*> out;    // statement lists by scope level
    std::vector<int> local_level;           // per object: scope level where a local was born (-1 otherwise)
    int pipe_level = -1;                    // scope level of an open pipeline body
    std::set<int> ticked;                   // child objects whose tick() is written
    std::set<int> assigned;                 // objects assigned at least once
    std::set<int> initialised;              // locals declared with a value
    std::map<int, int> side;                // child inputs: assigned before (1) or after (2) the child's tick
    std::vector<pending_wire> wires;
    std::vector<int> pending_pipes;         // pipeline objects not yet run
    std::vector<int> pending_rams;          // memories without their accesses yet
    int scopes = 0;  // hls::scope objects written (their C++ names)
  };
  state* s_ = nullptr;
  block& b() { return s_->b; }
  const block& b() const { return s_->b; }

  int add_object(object o) {
    b().objects.push_back(std::move(o));
    s_->otaint.emplace_back();
    s_->local_level.push_back(-1);
    return static_cast<int>(b().objects.size()) - 1;
  }
  int add_value(const ty& t, std::set<int> taint, bool from_pipe = false) {
    b().values.push_back(t);
    s_->vtaint.push_back(std::move(taint));
    s_->from_pipe.push_back(from_pipe);
    const int id = static_cast<int>(b().values.size()) - 1;
    s_->visible.back().push_back(id);
    return id;
  }
  int level() const { return static_cast<int>(s_->visible.size()) - 1; }
  std::vector<stmt>& out() { return *s_->out.back(); }
  std::set<int> cond_taint() const {
    std::set<int> t;
    for (const auto& c : s_->conds) t.insert(c.begin(), c.end());
    return t;
  }

  // -- values --
  std::vector<int> all_visible() const {
    std::vector<int> v;
    for (const auto& l : s_->visible) v.insert(v.end(), l.begin(), l.end());
    return v;
  }
  template <class P>
  int pick_value(P pred) {
    const auto vis = all_visible();
    std::vector<int> ok;
    const bool no_chain = s_->pipe_level >= 0 && !allow("pipeline-chain");
    for (int v : vis)
      if (pred(v) && !(no_chain && s_->from_pipe[static_cast<std::size_t>(v)])) ok.push_back(v);
    if (ok.empty()) return -1;
    // Recent values half of the time, so that chains grow deep.
    if (r_.chance(0.5)) {
      const int from = std::max(0, static_cast<int>(ok.size()) - 6);
      return ok[static_cast<std::size_t>(r_.range(from, static_cast<int>(ok.size()) - 1))];
    }
    return r_.pick(ok);
  }
  const ty& vt(int v) const { return b().values[static_cast<std::size_t>(v)]; }

  // An order comparison with a constant at or beyond the range of the other operand is
  // constant; with compare-constant-edge avoided it becomes an equality.
  void soften_edge_compare(stmt& s) {
    if (allow("compare-constant-edge") || s.o < op::lt || s.o > op::ge || s.a.size() != 2) return;
    if (s.a[0].is_const() == s.a[1].is_const()) return;
    const operand& c = s.a[0].is_const() ? s.a[0] : s.a[1];
    const ty t = vt(s.a[0].is_const() ? s.a[1].v : s.a[0].v);
    // Long doubles are close enough: a value near a bound counts as at it.
    const long double lo = t.s ? -std::ldexp(1.0L, t.w - 1) : 0.0L;
    const long double hi = t.s ? std::ldexp(1.0L, t.w - 1) - 1 : std::ldexp(1.0L, t.w) - 1;
    long double v = static_cast<long double>(c.lit);
    if (c.form == 2) {
      v = static_cast<long double>(c.bits);
      if (c.t.s && c.t.w < 128 && ((c.bits >> (c.t.w - 1)) & 1)) v -= std::ldexp(1.0L, c.t.w);
    }
    const long double margin = std::ldexp(1.0L, std::max(0, t.w - 60));
    if (!(v > lo + margin / 2 && v < hi - margin / 2)) s.o = (c.lit & 1) ? op::ne : op::eq;
  }

  int def(stmt s) {
    soften_edge_compare(s);
    std::vector<ty> types;
    std::set<int> taint;
    bool from_pipe = false;
    for (const auto& a : s.a) {
      types.push_back(a.is_const() ? const_type(a) : vt(a.v));
      if (a.is_const()) continue;
      taint.insert(s_->vtaint[static_cast<std::size_t>(a.v)].begin(), s_->vtaint[static_cast<std::size_t>(a.v)].end());
      from_pipe = from_pipe || s_->from_pipe[static_cast<std::size_t>(a.v)];
    }
    const auto t = result_type(s, types);
    if (!t) return -1;
    s.kind = sk::def;
    s.id = add_value(*t, std::move(taint), from_pipe);
    out().push_back(s);
    return s.id;
  }
  int read(int obj, int elem, int sub) {
    const object& o = b().objects[static_cast<std::size_t>(obj)];
    stmt s;
    s.o = op::read;
    s.obj = obj;
    s.elem = elem;
    s.p0 = sub;
    s.target = o.t;
    std::set<int> taint;
    if (o.kind == ok::in || o.kind == ok::child_out) taint.insert(obj);
    if (sub == 0 && (o.kind == ok::out || o.kind == ok::local || o.kind == ok::child_in)) taint = s_->otaint[static_cast<std::size_t>(obj)];
    if (sub == 1) taint = s_->otaint[static_cast<std::size_t>(obj)];
    s.kind = sk::def;
    s.id = add_value(o.t, std::move(taint));
    out().push_back(s);
    return s.id;
  }
  operand val(int v) {
    operand a;
    a.v = v;
    return a;
  }
  operand constant_operand(bool typed_ok) {
    operand c;
    const int k = r_.range(0, 9);
    if (typed_ok && allow("typed-constants") && k >= 8) {
      c.form = k == 8 ? 1 : 2;
      c.t = int_type();
      if (c.form == 1) {
        // uint<W>(N) checks that N fits.
        const int magnitude_bits = std::min(c.t.w - (c.t.s ? 1 : 0), 61);
        const long long hi = magnitude_bits > 0 ? (1LL << magnitude_bits) - 1 : 0;
        c.lit = static_cast<long long>(r_.next() % static_cast<std::uint64_t>(hi + 1));
        if (c.t.s && r_.chance(0.4)) c.lit = magnitude_bits > 0 ? -c.lit : -1;
      } else {
        c.bits = random_bits(c.t);
      }
      return c;
    }
    c.form = 0;
    if (k < 5) c.lit = r_.range(0, 16);
    else if (k < 8) c.lit = r_.range(0, 1 << 20);
    else c.lit = static_cast<long long>(r_.next() >> 2);
    if (r_.chance(0.3)) c.lit = -c.lit;
    return c;
  }

  // A value of type bit (a condition), made from a random value when none is visible.
  int want_bit() {
    if (r_.chance(0.6)) {
      const int v = pick_value([&](int x) { return vt(x).is_bit(); });
      if (v >= 0) return v;
    }
    for (int attempt = 0; attempt < 10; ++attempt) {
      const int x = pick_value([&](int y) { return !vt(y).fixed; });
      if (x < 0) break;
      stmt s;
      const int k = r_.range(0, 5);
      s.a = {val(x)};
      if (k == 0) s.o = op::ror;
      else if (k == 1) s.o = op::rxor;
      else if (k == 2) {
        s.o = op::bit;
        s.p0 = r_.range(0, vt(x).w - 1);
      } else {
        const op cmp[] = {op::eq, op::ne, op::lt, op::le, op::gt, op::ge};
        s.o = cmp[r_.range(0, 5)];
        const int y = pick_value([&](int z) { return !vt(z).fixed; });
        s.a.push_back(y >= 0 && r_.chance(0.6) ? val(y) : constant_operand(false));
        if (s.a[1].is_const() && s.a[1].form == 0) s.a[1].lit = s.a[1].lit % 8;
      }
      const int v = def(s);
      if (v >= 0) return v;
    }
    stmt s;
    s.o = op::zero;
    s.target = ty{false, 1, 0, false};
    return def(s);
  }

  // One random operator over visible values.
  int random_def() {
    for (int attempt = 0; attempt < 12; ++attempt) {
      const int a = pick_value([](int) { return true; });
      if (a < 0) return -1;
      const ty ta = vt(a);
      stmt s;
      const int k = r_.range(0, 99);
      auto other = [&](bool allow_const, bool typed) {
        if (allow_const && r_.chance(0.25)) return constant_operand(typed);
        const int y = pick_value([&](int z) { return !vt(z).fixed; });
        return y >= 0 ? val(y) : constant_operand(typed);
      };
      if (ta.fixed) {
        const int f = r_.range(0, 9);
        if (f < 3) {
          s.o = r_.chance(0.5) ? op::resize : (r_.chance(0.5) ? op::wrap : op::saturate);
          s.target = (s.o == op::resize && r_.chance(0.6)) ? any_type() : int_type();
          if (s.o == op::resize && !s.target.fixed && r_.chance(0.5)) {
            s.target = ty{true, std::min(width(), 48), r_.range(-2, 20), r_.chance(0.5)};
          }
          s.q = r_.range(0, 2);
          s.ov = r_.range(0, 1);
          s.a = {val(a)};
        } else if (f < 4) {
          s.o = op::raw;
          s.a = {val(a)};
        } else if (f < 7) {
          s.o = f == 4 ? op::fadd : (f == 5 ? op::fsub : op::fmul);
          const int y = pick_value([](int) { return true; });
          s.a = {val(a), y >= 0 && r_.chance(0.85) ? val(y) : constant_operand(false)};
          if (r_.chance(0.3)) std::swap(s.a[0], s.a[1]);
        } else if (f < 8) {
          s.o = r_.chance(0.5) ? op::fneg : (r_.chance(0.5) ? op::fshl : op::fshr);
          s.p0 = r_.range(0, allow("shift-by-width") ? ta.w + 1 : ta.w - 1);
          s.a = {val(a)};
        } else if (f < 9) {
          s.o = op::fcmp;
          s.p0 = r_.range(0, 5);
          const int y = pick_value([](int) { return true; });
          s.a = {val(a), y >= 0 ? val(y) : val(a)};
        } else {
          s.o = op::fselect;
          const int c = want_bit();
          const int y = pick_value([](int) { return true; });
          s.a = {val(c), val(a), val(y >= 0 ? y : a)};
        }
      } else if (k < 30) {
        const op ops[] = {op::add, op::sub, op::mul, op::band, op::bor, op::bxor};
        s.o = ops[r_.range(0, 5)];
        s.a = {val(a), other(true, true)};
        if (r_.chance(0.2)) std::swap(s.a[0], s.a[1]);
      } else if (k < 34) {
        s.o = r_.chance(0.5) ? op::neg : op::bnot;
        s.a = {val(a)};
      } else if (k < 40) {
        s.o = r_.chance(0.5) ? op::shl_c : op::shr_c;
        s.p0 = (allow("shift-by-width") && r_.chance(0.15)) ? r_.range(ta.w, ta.w + 3) : r_.range(0, std::max(0, ta.w - 1));
        s.p1 = r_.range(0, 1);
        s.a = {val(a)};
      } else if (k < 44 && allow("var-shift")) {
        s.o = r_.chance(0.5) ? op::shl_v : op::shr_v;
        const int n = pick_value([&](int z) { return !vt(z).fixed && !vt(z).s; });
        if (n < 0) continue;
        s.a = {val(a), val(n)};
      } else if (k < 52) {
        const op cmp[] = {op::eq, op::ne, op::lt, op::le, op::gt, op::ge};
        s.o = cmp[r_.range(0, 5)];
        s.a = {val(a), other(true, true)};
        if (!allow("compare-128")) {
          const ty tb = s.a[1].is_const() ? const_type(s.a[1]) : vt(s.a[1].v);
          if ((ta.w == 128 && !ta.s && tb.s) || (tb.w == 128 && !tb.s && ta.s)) continue;
        }
        if (r_.chance(0.2)) std::swap(s.a[0], s.a[1]);
      } else if (k < 58) {
        s.o = op::select;
        const int c = want_bit();
        s.a = {val(c), val(a), other(true, true)};
        if (r_.chance(0.3)) std::swap(s.a[1], s.a[2]);
      } else if (k < 66) {
        const int hi = r_.range(0, ta.w - 1);
        const int lo = r_.range(0, hi);
        const int kind = r_.range(0, 2);
        s.o = kind == 0 ? op::slice : (kind == 1 ? op::bit : op::index);
        s.p0 = hi;
        s.p1 = lo;
        s.a = {val(a)};
      } else if (k < 71) {
        s.o = op::cat;
        s.a = {val(a), other(false, false)};
        if (s.a[1].is_const()) {
          s.a[1].form = 2;
          s.a[1].t = ty{false, r_.range(1, 8), 0, r_.chance(0.5)};
          s.a[1].bits = r_.bits(s.a[1].t.w);
        }
        if (r_.chance(0.3)) {
          const int z = pick_value([&](int y) { return !vt(y).fixed; });
          if (z >= 0) s.a.push_back(val(z));
        }
        if (r_.chance(0.3)) std::swap(s.a[0], s.a[1]);
      } else if (k < 75) {
        const op red[] = {op::rand_, op::ror, op::rxor};
        s.o = red[r_.range(0, 2)];
        s.a = {val(a)};
      } else if (k < 78) {
        s.o = r_.chance(0.5) ? op::as_signed : op::as_unsigned;
        s.a = {val(a)};
      } else if (k < 86) {
        s.o = r_.chance(0.5) ? op::wrap : op::saturate;
        s.target = int_type();
        s.a = {val(a)};
      } else if (k < 92 && allow("fixed")) {
        if (r_.chance(0.5)) {
          s.o = op::to_fixed;
          s.target = ty{true, ta.w, r_.range(-3, ta.w + 3), ta.s};
        } else {
          s.o = op::resize;
          s.target = any_type();
          if (r_.chance(0.5)) s.target = ty{true, std::min(width(), 48), r_.range(-2, 24), r_.chance(0.5)};
          s.q = r_.range(0, 2);
          s.ov = r_.range(0, 1);
        }
        s.a = {val(a)};
      } else if (k < 95 && ta.is_bit()) {
        s.o = r_.chance(0.4) ? op::lnot : (r_.chance(0.5) ? op::land : op::lor);
        s.a = {val(a)};
        if (s.o != op::lnot) s.a.push_back(val(want_bit()));
      } else if (k < 98) {
        s.o = op::bit_at;
        const int n = pick_value([&](int z) { return !vt(z).fixed && !vt(z).s; });
        if (n < 0) continue;
        s.a = {val(a), val(n)};
      } else {
        // Re-read an object in the middle of the behaviour.
        const int v = read_some_object();
        if (v >= 0) return v;
        continue;
      }
      if (r_.chance(0.12)) s.name = fresh_name();
      const int v = def(s);
      if (v >= 0) return v;
    }
    return -1;
  }

  // Reads a local, an output, a register's next or a child's output, as a new value.
  int read_some_object() {
    std::vector<std::pair<int, int>> c;  // object, sub
    for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
      const object& o = b().objects[static_cast<std::size_t>(k)];
      if (!o.alive) continue;
      // A local from outside a pipeline body may hold another pipeline's result.
      const bool outer_local = s_->pipe_level >= 0 && s_->local_level[static_cast<std::size_t>(k)] < s_->pipe_level;
      const bool zero_local = !s_->assigned.count(k) && !s_->initialised.count(k) && !allow("compare-constant-edge");
      if (o.kind == ok::local && visible_local(k) && !(outer_local && !allow("pipeline-chain")) && !zero_local) c.push_back({k, 0});
      if (!allow("read-back")) continue;
      // An output read before it is assigned is the constant zero (a constant comparison later).
      const bool zero = !s_->assigned.count(k) && !allow("compare-constant-edge");
      if (o.kind == ok::out && o.role == 0 && s_->pipe_level < 0 && !zero) c.push_back({k, 0});
      if (o.kind == ok::reg && s_->pipe_level < 0) c.push_back({k, 1});
    }
    if (c.empty()) return -1;
    const auto [obj, sub] = r_.pick(c);
    const object& o = b().objects[static_cast<std::size_t>(obj)];
    return read(obj, o.count ? r_.range(0, o.count - 1) : -1, sub);
  }
  bool visible_local(int obj) const {
    const int l = s_->local_level[static_cast<std::size_t>(obj)];
    return l >= 0 && l <= level() && local_alive_.count(obj);
  }
  std::set<int> local_alive_;  // locals whose scope is still open

  // -- assignments --

  // Whether assigning a value with this taint (and the enclosing conditions) to obj keeps
  // the design free of combinational loops and keeps stream outputs in discipline.
  bool may_assign(int obj, const std::set<int>& t) {
    const object& o = b().objects[static_cast<std::size_t>(obj)];
    if (o.kind == ok::child_in) {
      if (level() > 0 && !allow("child-input-when")) return false;
      const int side = s_->ticked.count(o.parent) ? 2 : 1;
      auto it = s_->side.find(obj);
      if (it != s_->side.end() && it->second != side && !allow("child-input-twice")) return false;
      for (int x : reach_from(obj))
        if (t.count(x)) return false;
    }
    return true;
  }
  // Child outputs that a child input reaches combinationally through the children and the
  // parent's current wiring.
  std::set<int> reach_from(int child_in) {
    std::set<int> seen;
    std::vector<int> stack{child_in};
    std::set<int> visited_in;
    while (!stack.empty()) {
      const int y = stack.back();
      stack.pop_back();
      if (!visited_in.insert(y).second) continue;
      const object& in = b().objects[static_cast<std::size_t>(y)];
      const auto& dep = deps_[static_cast<std::size_t>(b().objects[static_cast<std::size_t>(in.parent)].block)];
      for (int z = 0; z < static_cast<int>(b().objects.size()); ++z) {
        const object& out = b().objects[static_cast<std::size_t>(z)];
        if (out.kind != ok::child_out || out.parent != in.parent) continue;
        auto it = dep.find(out.leaf);
        if (it == dep.end() || !it->second.count(in.leaf)) continue;
        if (!seen.insert(z).second) continue;
        for (int y2 = 0; y2 < static_cast<int>(b().objects.size()); ++y2) {
          if (b().objects[static_cast<std::size_t>(y2)].kind == ok::child_in && s_->otaint[static_cast<std::size_t>(y2)].count(z))
            stack.push_back(y2);
        }
      }
    }
    return seen;
  }
  // The block inputs a taint depends on, through the children.
  std::set<int> expand(const std::set<int>& t) {
    std::set<int> result, done;
    std::vector<int> stack(t.begin(), t.end());
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      if (!done.insert(x).second) continue;
      const object& o = b().objects[static_cast<std::size_t>(x)];
      if (o.kind == ok::in) {
        result.insert(x);
        continue;
      }
      if (o.kind != ok::child_out) continue;
      const auto& dep = deps_[static_cast<std::size_t>(b().objects[static_cast<std::size_t>(o.parent)].block)];
      auto it = dep.find(o.leaf);
      if (it == dep.end()) continue;
      for (int y = 0; y < static_cast<int>(b().objects.size()); ++y) {
        const object& in = b().objects[static_cast<std::size_t>(y)];
        if (in.kind == ok::child_in && in.parent == o.parent && it->second.count(in.leaf)) {
          for (int z : s_->otaint[static_cast<std::size_t>(y)]) stack.push_back(z);
        }
      }
    }
    return result;
  }

  bool assign(int obj, int elem, int v) {
    std::set<int> t = s_->vtaint[static_cast<std::size_t>(v)];
    const auto c = cond_taint();
    t.insert(c.begin(), c.end());
    if (!may_assign(obj, t)) return false;
    stmt s;
    s.kind = sk::assign;
    s.obj = obj;
    s.elem = elem;
    s.src = val(v);
    s.has_src = true;
    s.q = r_.range(0, 2);
    s.ov = r_.range(0, 1);
    out().push_back(s);
    auto& ot = s_->otaint[static_cast<std::size_t>(obj)];
    ot.insert(t.begin(), t.end());
    s_->assigned.insert(obj);
    const object& o = b().objects[static_cast<std::size_t>(obj)];
    if (o.kind == ok::child_in) s_->side[obj] = s_->ticked.count(o.parent) ? 2 : 1;
    return true;
  }

  // A random assignment to something assignable at this point.
  void random_assign() {
    std::vector<int> targets;
    for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
      const object& o = b().objects[static_cast<std::size_t>(k)];
      if (!o.alive) continue;
      if (s_->pipe_level >= 0) {
        // A pipeline body assigns only its own locals.
        if (o.kind == ok::local && visible_local(k) && s_->local_level[static_cast<std::size_t>(k)] >= s_->pipe_level) targets.push_back(k);
        continue;
      }
      if (o.kind == ok::local && visible_local(k)) targets.push_back(k);
      if (o.kind == ok::out && o.role == 0) targets.push_back(k);
      if (o.kind == ok::reg) targets.push_back(k);
      if (o.kind == ok::child_in && o.role == 0) targets.push_back(k);
    }
    if (targets.empty()) return;
    const int obj = r_.pick(targets);
    const object& o = b().objects[static_cast<std::size_t>(obj)];
    const int v = pick_value([](int) { return true; });
    if (v < 0) return;
    assign(obj, o.count ? r_.range(0, o.count - 1) : -1, v);
  }

  void declare_local() {
    object o;
    o.kind = ok::local;
    o.t = any_type();
    o.cxx = fmt::format("l{}", b().objects.size());
    const int obj = add_object(o);
    s_->local_level[static_cast<std::size_t>(obj)] = level();
    local_alive_.insert(obj);
    locals_by_level_[level()].push_back(obj);
    stmt s;
    s.kind = sk::local;
    s.obj = obj;
    const int v = r_.chance(0.7) ? pick_value([](int) { return true; }) : -1;
    if (v >= 0) {
      s.src = val(v);
      s.has_src = true;
      s_->otaint[static_cast<std::size_t>(obj)] = s_->vtaint[static_cast<std::size_t>(v)];
      s_->initialised.insert(obj);
    }
    s.q = r_.range(0, 2);
    s.ov = r_.range(0, 1);
    out().push_back(s);
  }
  std::map<int, std::vector<int>> locals_by_level_;

  // -- scopes of statement lists --
  void open(std::vector<stmt>* list, std::set<int> cond) {
    s_->visible.emplace_back();
    s_->out.push_back(list);
    s_->conds.push_back(std::move(cond));
  }
  void close() {
    for (int obj : locals_by_level_[level()]) local_alive_.erase(obj);
    locals_by_level_.erase(level());
    s_->visible.pop_back();
    s_->out.pop_back();
    s_->conds.pop_back();
  }

  // A when/elsewhen/otherwise chain with random bodies, nested up to `depth` more levels.
  void random_when(int depth) {
    stmt w;
    w.kind = sk::when;
    const int branches = r_.range(1, 3);
    std::vector<int> conds;
    for (int k = 0; k < branches; ++k) conds.push_back(want_bit());
    const bool otherwise = r_.chance(0.5);
    w.form = (branches == 1 && otherwise && r_.chance(0.4)) ? 1 : 0;
    w.conds = conds;
    if (otherwise) w.conds.push_back(-1);
    w.bodies.resize(w.conds.size());
    std::set<int> ct;
    for (int c : conds) ct.insert(s_->vtaint[static_cast<std::size_t>(c)].begin(), s_->vtaint[static_cast<std::size_t>(c)].end());
    // The chain is pushed first so that definitions inside the bodies stay inside them.
    out().push_back(w);
    const std::size_t at = out().size() - 1;
    for (std::size_t k = 0; k < w.conds.size(); ++k) {
      std::vector<stmt> body;
      open(&body, ct);
      if (allow("scope") && r_.chance(0.1)) add_scope();
      const int n = r_.range(1, 4);
      for (int i = 0; i < n; ++i) branch_statement(depth);
      close();
      (*s_->out.back())[at].bodies[k] = std::move(body);
    }
  }
  void branch_statement(int depth) {
    const int k = r_.range(0, 99);
    if (k < 35) random_def();
    else if (k < 75) random_assign();
    else if (k < 82) declare_local();
    else if (k < 90 && depth > 0 && allow("when")) random_when(depth - 1);
    else if (s_->pipe_level < 0) ram_call_in_branch();
    else random_def();
  }
  void add_scope() {
    stmt s;
    s.kind = sk::scope;
    s.name = fresh_name();
    s.id = s_->scopes++;
    out().push_back(s);
  }

  // -- memories --
  void add_rams(int count) {
    for (int k = 0; k < count; ++k) {
      object m;
      m.kind = ok::ram;
      m.hname = fresh_name();
      m.t = (allow("fixed") && r_.chance(0.15)) ? ty{true, r_.range(1, 24), r_.range(-2, 10), r_.chance(0.5)}
                                                : ty{false, r_.range(1, allow("wide") && r_.chance(0.2) ? 100 : 32), 0, r_.chance(0.3)};
      m.count = (allow("ram-arrays") && r_.chance(0.15)) ? r_.range(1, 3) : 0;
      m.depth = r_.chance(0.5) ? (1 << r_.range(1, 6)) : r_.range(2, 40);
      std::vector<int> kinds{0};
      if (allow("ram-write-first")) kinds.push_back(1);
      if (allow("ram-undefined")) kinds.push_back(2);
      if (allow("spram")) kinds.push_back(3);
      const int kind = r_.pick(kinds);
      m.ram_kind = kind == 3 ? 1 : 0;
      m.rule = kind == 3 ? 0 : kind;
      if (allow("ram-contents") && r_.chance(0.3)) {
        const int words = r_.range(1, m.depth);
        for (int wv = 0; wv < words * std::max(1, m.count); ++wv) m.init.push_back(r_.bits(m.t.w));
      }
      m.cxx = fmt::format("m{}", b().objects.size());
      const int obj = add_object(m);
      s_->pending_rams.push_back(obj);
    }
  }
  int addr_width(const object& m) const {
    int w = 0;
    while ((1LL << w) < m.depth) ++w;
    return w;
  }
  // An address that is always below the depth: wrapped, then folded once when the depth is
  // not a power of two (2^w < 2 * depth).
  int legal_address(const object& m) {
    const int w = addr_width(m);
    const ty at{false, w, 0, false};
    // Narrow sources make reads and writes of one address frequent.
    int x = pick_value([&](int v) { return !vt(v).fixed && vt(v).w <= w + 2; });
    if (x < 0 || r_.chance(0.3)) x = pick_value([&](int v) { return !vt(v).fixed; });
    if (x < 0) return -1;
    stmt s;
    s.o = op::wrap;
    s.target = at;
    s.a = {val(x)};
    int a = def(s);
    if ((1LL << w) == m.depth || a < 0) return a;
    stmt ge;
    ge.o = op::ge;
    operand depth_c;
    depth_c.lit = m.depth;
    ge.a = {val(a), depth_c};
    const int over = def(ge);
    stmt minus;
    minus.o = op::sub;
    minus.a = {val(a), depth_c};
    const int folded_raw = def(minus);
    stmt fw;
    fw.o = op::wrap;
    fw.target = at;
    fw.a = {val(folded_raw)};
    const int folded = def(fw);
    stmt sel;
    sel.o = op::select;
    sel.a = {val(over), val(folded), val(a)};
    return def(sel);
  }
  std::vector<operand> word_operands(const object& m) {
    std::vector<operand> v;
    for (int k = 0; k < std::max(1, m.count); ++k) {
      const int x = pick_value([](int) { return true; });
      v.push_back(val(x));
    }
    return v;
  }
  void ram_stmt(sk kind, int obj, std::vector<operand> args) {
    stmt s;
    s.kind = kind;
    s.obj = obj;
    s.args = std::move(args);
    s.q = r_.range(0, 2);
    s.ov = r_.range(0, 1);
    out().push_back(s);
  }
  // Read-first and write-first block RAMs take any calls, in any branch.
  void ram_call_in_branch(int chosen = -1) {
    std::vector<int> rams;
    for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
      const object& o = b().objects[static_cast<std::size_t>(k)];
      if (o.alive && o.kind == ok::ram && o.ram_kind == 0 && o.rule != 2) rams.push_back(k);
    }
    if (chosen >= 0) rams = {chosen};
    if (rams.empty()) {
      random_assign();
      return;
    }
    const int obj = r_.pick(rams);
    const object m = b().objects[static_cast<std::size_t>(obj)];
    const int a = legal_address(m);
    if (a < 0) return;
    if (r_.chance(0.5)) {
      ram_stmt(sk::ram_read, obj, {val(a)});
    } else {
      auto args = word_operands(m);
      args.insert(args.begin(), val(a));
      ram_stmt(sk::ram_write, obj, std::move(args));
    }
  }
  // The accesses of one memory, legal for its kind and rule by construction.
  void ram_accesses(int obj) {
    const object m = b().objects[static_cast<std::size_t>(obj)];
    const bool access = allow("ram-access") && r_.chance(0.3);
    if (m.ram_kind == 0 && m.rule != 2 && !access) {
      const int n = r_.range(1, 3);
      if (!allow("read-only-ram")) {
        // At least one write that always happens.
        const int a = legal_address(m);
        if (a >= 0) {
          auto args = word_operands(m);
          args.insert(args.begin(), val(a));
          ram_stmt(sk::ram_write, obj, std::move(args));
        }
      }
      for (int k = 0; k < n; ++k) {
        if (allow("when") && r_.chance(0.5)) {
          stmt w;
          w.kind = sk::when;
          const int c = want_bit();
          w.conds = {c};
          if (r_.chance(0.4)) w.conds.push_back(-1);
          w.bodies.resize(w.conds.size());
          out().push_back(w);
          const std::size_t at = out().size() - 1;
          for (std::size_t i = 0; i < w.conds.size(); ++i) {
            std::vector<stmt> body;
            open(&body, s_->vtaint[static_cast<std::size_t>(c)]);
            ram_call_in_branch(obj);
            close();
            out()[at].bodies[i] = std::move(body);
          }
        } else {
          ram_call_in_branch(obj);
        }
      }
      return;
    }
    const int we = want_bit();
    const int re = want_bit();
    const int wa = legal_address(m);
    const int ra = (access || r_.chance(0.5)) ? wa : legal_address(m);
    if (wa < 0 || ra < 0) return;
    auto data = word_operands(m);
    if (access) {
      // One address for both ports: a read with a write is legal only for read-first and
      // write-first block RAM.
      int ren = re;
      if (m.ram_kind == 1 || m.rule == 2) {
        stmt nw;
        nw.o = op::lnot;
        nw.a = {val(we)};
        stmt both;
        both.o = op::land;
        both.a = {val(re), val(def(nw))};
        ren = def(both);
      }
      std::vector<operand> args{val(wa), val(ren), val(we)};
      args.insert(args.end(), data.begin(), data.end());
      ram_stmt(sk::ram_access, obj, std::move(args));
      return;
    }
    if (m.ram_kind == 1) {
      // SPRAM: a write, else a read.
      stmt w;
      w.kind = sk::when;
      w.conds = {we, re};
      w.bodies.resize(2);
      std::vector<operand> wargs{val(wa)};
      wargs.insert(wargs.end(), data.begin(), data.end());
      stmt wr;
      wr.kind = sk::ram_write;
      wr.obj = obj;
      wr.args = wargs;
      w.bodies[0].push_back(wr);
      stmt rd;
      rd.kind = sk::ram_read;
      rd.obj = obj;
      rd.args = {val(ra)};
      w.bodies[1].push_back(rd);
      out().push_back(w);
      return;
    }
    // Undefined read-during-write: the read is dropped when it would meet the write.
    stmt same;
    same.o = op::eq;
    same.a = {val(ra), val(wa)};
    stmt clash;
    clash.o = op::land;
    clash.a = {val(we), val(def(same))};
    stmt no_clash;
    no_clash.o = op::lnot;
    no_clash.a = {val(def(clash))};
    stmt guard;
    guard.o = op::land;
    guard.a = {val(re), val(def(no_clash))};
    const int rguard = def(guard);
    for (int k = 0; k < 2; ++k) {
      stmt w;
      w.kind = sk::when;
      w.conds = {k == 0 ? we : rguard};
      w.bodies.resize(1);
      stmt call;
      call.kind = k == 0 ? sk::ram_write : sk::ram_read;
      call.obj = obj;
      if (k == 0) {
        call.args = {val(wa)};
        call.args.insert(call.args.end(), data.begin(), data.end());
      } else {
        call.args = {val(ra)};
      }
      w.bodies[0].push_back(call);
      out().push_back(w);
    }
  }

  // -- pipelines --
  void run_pipeline(int obj) {
    const object p = b().objects[static_cast<std::size_t>(obj)];
    stmt s;
    s.kind = sk::pipeline;
    s.obj = obj;
    const bool stream = stream_pipe_ == obj;
    const int valid = stream_in_valid_ >= 0 && (stream || r_.chance(0.4)) ? read_cached(stream_in_valid_) : want_bit();
    const int ready = stream_out_ready_ >= 0 && (stream || r_.chance(0.4)) ? read_cached(stream_out_ready_) : want_bit();
    s.args = {val(valid), val(ready)};
    s.bodies.resize(1);
    out().push_back(s);
    const std::size_t at = out().size() - 1;
    std::vector<stmt> body;
    std::set<int> data_taint;
    open(&body, {});
    s_->pipe_level = level();
    const int per_stage = r_.range(1, 3 + o_.size);
    std::vector<int> made;
    for (int st = 0; st <= p.stages; ++st) {
      for (int k = 0; k < per_stage; ++k) {
        if (allow("pipeline-when") && allow("when") && r_.chance(0.15)) {
          declare_local();
          random_when(0);
        } else {
          const int v = random_def();
          if (v >= 0) made.push_back(v);
        }
      }
      if (st < p.stages) {
        stmt mark;
        mark.kind = sk::stage;
        out().push_back(mark);
      }
    }
    // The body returns one or two of the values it made (or read).
    std::vector<int> rets;
    const int n = r_.range(1, 2);
    for (int k = 0; k < n; ++k) {
      int v = pick_value([](int) { return true; });
      if (v >= 0) rets.push_back(v);
    }
    if (rets.empty()) rets.push_back(want_bit());
    for (int v : rets) data_taint.insert(s_->vtaint[static_cast<std::size_t>(v)].begin(), s_->vtaint[static_cast<std::size_t>(v)].end());
    s_->pipe_level = -1;
    close();
    auto& ps = out()[at];
    ps.bodies[0] = std::move(body);
    ps.rets = rets;
    // Results: valid, ready, then the data leaves.
    const bool comb = p.stages == 0;
    ps.ids.push_back(add_value(ty{false, 1, 0, false}, comb ? s_->vtaint[static_cast<std::size_t>(valid)] : std::set<int>{}));
    ps.ids.push_back(add_value(ty{false, 1, 0, false}, s_->vtaint[static_cast<std::size_t>(ready)]));
    for (int v : rets) ps.ids.push_back(add_value(vt(v), comb ? data_taint : std::set<int>{}, !comb));
    pipe_results_[obj] = ps.ids;
  }
  std::map<int, std::vector<int>> pipe_results_;
  int stream_in_valid_ = -1, stream_out_ready_ = -1;
  int stream_pipe_ = -1;  // the pipeline between the block's streams (pattern 0)
  // The stream chain through the children: its last valid/data, the ready sink of its last
  // child, and the ready of its first child (for the block's own input stream).
  int chain_valid_ = -1, chain_data_ = -1, chain_ready_sink_ = -1, parent_ready_source_ = -1;
  std::map<int, int> read_cache_;
  int read_cached(int obj) {
    // Reads of ports at the top level are shared (they never change within a cycle).
    auto it = read_cache_.find(obj);
    if (it != read_cache_.end()) return it->second;
    const int v = read(obj, -1, 0);
    if (level() == 0) read_cache_[obj] = v;
    return v;
  }

  // -- children --
  void tick(int child) {
    stmt s;
    s.kind = sk::tick;
    s.obj = child;
    out().push_back(s);
    s_->ticked.insert(child);
    // Some of the child's plain outputs join the values the parent computes with.
    for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
      const object& o = b().objects[static_cast<std::size_t>(k)];
      if (o.kind != ok::child_out || o.parent != child || o.role != 0 || !r_.chance(0.7)) continue;
      if (o.count) {
        for (int e = 0; e < o.count; ++e) read(k, e, 0);
      } else {
        read_cached(k);
      }
    }
  }
  // Wires whose source can be read now.
  void try_wires(bool all) {
    for (std::size_t k = 0; k < s_->wires.size();) {
      const auto w = s_->wires[k];
      const object& src = b().objects[static_cast<std::size_t>(std::max(w.src, 0))];
      const bool ready = w.src < 0 || src.kind != ok::child_out || s_->ticked.count(src.parent);
      if (ready && (all || r_.chance(0.5))) {
        int v = -1;
        if (w.src >= 0) v = read_cached_child(w.src);
        else v = pick_value([](int) { return true; });
        if (v >= 0) {
          const bool in_when = !all && allow("when") && r_.chance(0.1);
          if (in_when) {
            stmt wh;
            wh.kind = sk::when;
            wh.conds = {want_bit()};
            wh.bodies.resize(1);
            out().push_back(wh);
            const std::size_t at = out().size() - 1;
            std::vector<stmt> body;
            open(&body, s_->vtaint[static_cast<std::size_t>(out()[at].conds[0])]);
            assign(w.dst, -1, v);
            close();
            out()[at].bodies[0] = std::move(body);
          } else if (!assign(w.dst, -1, v)) {
            // A combinational loop otherwise: drive it from a register or a constant instead.
            const int clean = pick_value([&](int x) { return s_->vtaint[static_cast<std::size_t>(x)].empty(); });
            if (clean >= 0) assign(w.dst, -1, clean);
          }
        }
        s_->wires.erase(s_->wires.begin() + static_cast<long>(k));
        continue;
      }
      ++k;
    }
  }
  int read_cached_child(int obj) {
    if (level() == 0) return read_cached(obj);
    return read(obj, -1, 0);
  }

  // -- whole blocks --
  int make_block(int depth);
  std::map<int, std::set<int>> dependencies();

  rng r_;
  options o_;
  design d_;
  std::set<std::string> legal_modules_;
  // Per block: out leaf object -> the in leaf objects it depends on combinationally.
  std::vector<std::map<int, std::set<int>>> deps_;
  std::vector<int> child_pool_;  // blocks that may be reused as children (for shared modules)
};

std::map<int, std::set<int>> generator::dependencies() {
  std::map<int, std::set<int>> d;
  for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
    const object& o = b().objects[static_cast<std::size_t>(k)];
    if (o.kind == ok::out) d[k] = expand(s_->otaint[static_cast<std::size_t>(k)]);
  }
  return d;
}

int generator::make_block(int depth) {
  // Children first: their templates precede this one.
  struct child_plan {
    int block;
    std::string name;
  };
  std::vector<child_plan> children;
  if (depth < o_.max_depth && allow("children")) {
    const int n = r_.range(0, depth == 0 ? 3 : 2);
    for (int k = 0; k < n; ++k) {
      int cb;
      if (!child_pool_.empty() && allow("shared-child") && r_.chance(0.3)) cb = r_.pick(child_pool_);
      else cb = make_block(depth + 1);
      // A prefix no signal name has.
      children.push_back({cb, allow("instance-name-as-signal") ? fresh_name() : fmt::format("u{}_{}", k, fresh_name())});
    }
  }

  state st;
  s_ = &st;
  const int index = static_cast<int>(d_.blocks.size());
  b().tmpl = depth == 0 ? "top" : fmt::format("b{}", index);
  b().module_name = module_name_for(index);
  st.visible.emplace_back();
  st.out.push_back(&b().body);
  st.conds.emplace_back();
  local_alive_.clear();
  locals_by_level_.clear();
  read_cache_.clear();
  pipe_results_.clear();
  stream_in_valid_ = stream_out_ready_ = -1;
  stream_pipe_ = -1;

  // Interface: plain ports, and a stream each way for a child (and often for the top).
  auto port = [&](ok kind) {
    object o;
    o.kind = kind;
    o.hname = fresh_name();
    o.t = any_type();
    if (allow("array-ports") && r_.chance(0.1)) o.count = r_.range(1, 3);
    o.cxx = fmt::format("{}{}", kind == ok::in ? "i" : "o", b().objects.size());
    return add_object(o);
  };
  const bool streams = depth > 0 || r_.chance(0.5) || !children.empty();
  int s_in = -1, s_out = -1;
  const int n_in = r_.range(1, 2 + o_.size / 2), n_out = r_.range(1, 2 + o_.size / 2);
  for (int k = 0; k < n_in; ++k) port(ok::in);
  auto stream = [&](bool in) {
    object s;
    s.kind = in ? ok::stream_in : ok::stream_out;
    s.hname = fresh_name();
    s.t = int_type();
    if (r_.chance(0.15) && allow("fixed")) s.t = ty{true, r_.range(2, 30), r_.range(-2, 20), r_.chance(0.5)};
    s.cxx = fmt::format("s{}", b().objects.size());
    const int so = add_object(s);
    const std::string base = s.cxx;
    const ty t = s.t;
    const std::string parts[] = {"valid", "data", "ready"};
    for (int role = 1; role <= 3; ++role) {
      object leaf;
      const bool leaf_in = in ? role != 3 : role == 3;
      leaf.kind = leaf_in ? ok::in : ok::out;
      leaf.t = role == 2 ? t : ty{false, 1, 0, false};
      leaf.cxx = base + "." + parts[role - 1];
      leaf.parent = so;
      leaf.role = role;
      leaf.hname = b().objects[static_cast<std::size_t>(so)].hname + "_" + parts[role - 1];
      add_object(leaf);
    }
    return so;
  };
  if (streams) s_in = stream(true);
  for (int k = 0; k < n_out; ++k) port(ok::out);
  if (streams) s_out = stream(false);

  // State.
  const int n_regs = r_.range(0, 1 + o_.size / 2);
  for (int k = 0; k < n_regs; ++k) {
    object r;
    r.kind = ok::reg;
    r.hname = fresh_name();
    r.t = any_type();
    if (allow("array-regs") && r_.chance(0.12)) r.count = r_.range(1, 3);
    for (int e = 0; e < std::max(1, r.count); ++e) r.init.push_back(random_bits(r.t));
    r.cxx = fmt::format("r{}", b().objects.size());
    add_object(r);
  }
  if (allow("rams") && r_.chance(0.4)) add_rams(r_.range(1, 2));
  std::vector<int> pipes;
  if (allow("pipelines") && r_.chance(0.4)) {
    const int n = r_.range(1, 2);
    for (int k = 0; k < n; ++k) {
      object p;
      p.kind = ok::pipeline;
      p.hname = fresh_name();
      p.stages = r_.range(0, 3);
      if (p.stages == 0 && r_.chance(0.5)) p.stages = 1;
      p.cxx = fmt::format("p{}", b().objects.size());
      pipes.push_back(add_object(p));
    }
  }
  st.pending_pipes = pipes;
  // Children and the parent-side view of their ports.
  std::vector<int> child_objs;
  for (const auto& c : children) {
    object inst;
    inst.kind = ok::child;
    inst.hname = c.name;
    inst.block = c.block;
    inst.cxx = fmt::format("c{}", b().objects.size());
    const int co = add_object(inst);
    child_objs.push_back(co);
    const block& cb = d_.blocks[static_cast<std::size_t>(c.block)];
    for (int k = 0; k < static_cast<int>(cb.objects.size()); ++k) {
      const object& leaf = cb.objects[static_cast<std::size_t>(k)];
      if (leaf.kind != ok::in && leaf.kind != ok::out) continue;
      object p;
      p.kind = leaf.kind == ok::in ? ok::child_in : ok::child_out;
      p.t = leaf.t;
      p.count = leaf.count;
      p.cxx = b().objects[static_cast<std::size_t>(co)].cxx + "->" + leaf.cxx;
      p.parent = co;
      p.leaf = k;
      p.role = leaf.role;
      add_object(p);
    }
  }

  // Wiring plan: streams in a chain through the children in a random order (parent's input
  // stream, children, parent's output stream); plain child inputs from any value.
  // A leaf of one of this block's own streams.
  auto leaf_of = [&](int stream_obj, int role) {
    if (stream_obj < 0) return -1;
    for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
      const object& o = b().objects[static_cast<std::size_t>(k)];
      if (o.parent == stream_obj && o.role == role && (o.kind == ok::in || o.kind == ok::out)) return k;
    }
    return -1;
  };
  // Child stream leaves: find the child's stream_in and stream_out by role and direction.
  auto child_stream = [&](int co, bool in, int role) {
    for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
      const object& o = b().objects[static_cast<std::size_t>(k)];
      if (o.parent != co || o.role != role) continue;
      const block& cb = d_.blocks[static_cast<std::size_t>(b().objects[static_cast<std::size_t>(co)].block)];
      const object& leaf = cb.objects[static_cast<std::size_t>(o.leaf)];
      const bool leaf_of_in_stream = cb.objects[static_cast<std::size_t>(leaf.parent)].kind == ok::stream_in;
      if (leaf_of_in_stream == in) return k;
    }
    return -1;
  };
  parent_ready_source_ = chain_valid_ = chain_data_ = chain_ready_sink_ = -1;
  {
    std::vector<int> order = child_objs;
    for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[static_cast<std::size_t>(r_.range(0, static_cast<int>(k) - 1))]);
    // Sources of valid/data and the sinks of ready along the chain.
    int up_valid = s_in >= 0 ? leaf_of(s_in, 1) : -1, up_data = s_in >= 0 ? leaf_of(s_in, 2) : -1;
    int up_ready_sink = -1;  // an object that takes the next stage's ready (child_in), or -1 (parent output: final phase)
    std::vector<std::pair<int, int>> ready_links;  // (child_in ready sink, child_out ready source)
    for (int co : order) {
      const int in_valid = child_stream(co, true, 1), in_data = child_stream(co, true, 2), in_ready = child_stream(co, true, 3);
      if (in_valid < 0) continue;
      if (up_valid >= 0) st.wires.push_back({in_valid, up_valid});
      if (up_data >= 0) st.wires.push_back({in_data, up_data});
      if (up_ready_sink >= 0) st.wires.push_back({up_ready_sink, in_ready});
      else parent_ready_source_ = in_ready;
      up_valid = child_stream(co, false, 1);
      up_data = child_stream(co, false, 2);
      up_ready_sink = child_stream(co, false, 3);
    }
    chain_valid_ = up_valid;
    chain_data_ = up_data;
    chain_ready_sink_ = up_ready_sink;
    if (order.empty()) parent_ready_source_ = -1;
    // Plain child inputs.
    for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
      const object& o = b().objects[static_cast<std::size_t>(k)];
      if (o.kind == ok::child_in && o.role == 0 && r_.chance(0.85)) {
        int src = -1;
        if (r_.chance(0.4)) {
          // Another child's output (loops are refused when the wire is made).
          std::vector<int> outs;
          for (int z = 0; z < static_cast<int>(b().objects.size()); ++z)
            if (b().objects[static_cast<std::size_t>(z)].kind == ok::child_out && b().objects[static_cast<std::size_t>(z)].parent != o.parent && b().objects[static_cast<std::size_t>(z)].count == 0)
              outs.push_back(z);
          if (!outs.empty()) src = r_.pick(outs);
        }
        if (o.count == 0) st.wires.push_back({k, src});
      }
    }
  }

  // Reads of inputs, registers and memories at the start.
  for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
    const object& o = b().objects[static_cast<std::size_t>(k)];
    if (o.kind == ok::in) {
      if (o.count) {
        for (int e = 0; e < o.count; ++e) read(k, e, 0);
      } else {
        read_cached(k);
      }
    }
    if (o.kind == ok::reg) {
      for (int e = 0; e < std::max(1, o.count); ++e) read(k, o.count ? e : -1, 0);
    }
    if (o.kind == ok::ram && r_.chance(0.8)) {
      for (int e = 0; e < std::max(1, o.count); ++e) read(k, o.count ? e : -1, 2);
    }
  }
  if (s_in >= 0) stream_in_valid_ = leaf_of(s_in, 1);
  if (s_out >= 0) stream_out_ready_ = leaf_of(s_out, 3);
  if (allow("scope") && r_.chance(0.15)) add_scope();

  // Pattern of the stream between the ports (children have a meaningful one more often).
  const int pattern = streams ? r_.range(0, 2) : -1;  // 0 pipeline, 1 register slice, 2 random logic
  if (pattern == 0 && pipes.empty() && allow("pipelines")) {
    object p;
    p.kind = ok::pipeline;
    p.hname = fresh_name();
    p.stages = r_.range(0, 3);
    p.cxx = fmt::format("p{}", b().objects.size());
    const int po = add_object(p);
    pipes.push_back(po);
    st.pending_pipes.push_back(po);
  }
  if (pattern == 0 && !pipes.empty()) stream_pipe_ = pipes.front();
  int slice_full = -1, slice_item = -1;
  if (pattern == 1 && children.empty()) {
    object full;
    full.kind = ok::reg;
    full.hname = fresh_name();
    full.t = ty{false, 1, 0, false};
    full.init = {0};
    full.cxx = fmt::format("r{}", b().objects.size());
    slice_full = add_object(full);
    object item;
    item.kind = ok::reg;
    item.hname = fresh_name();
    item.t = b().objects[static_cast<std::size_t>(s_out)].t;
    item.init = {random_bits(item.t)};
    item.cxx = fmt::format("r{}", b().objects.size());
    slice_item = add_object(item);
  }

  // The behaviour: random statements, with the children's ticks, wiring, pipelines and
  // memory accesses spread among them.
  const int steps = 6 + o_.size * r_.range(3, 8);
  std::vector<int> unticked = child_objs;
  for (int step = 0; step < steps; ++step) {
    const int k = r_.range(0, 99);
    if (!unticked.empty() && r_.chance(0.12)) {
      const std::size_t i = static_cast<std::size_t>(r_.range(0, static_cast<int>(unticked.size()) - 1));
      tick(unticked[i]);
      unticked.erase(unticked.begin() + static_cast<long>(i));
      continue;
    }
    if (!st.wires.empty() && r_.chance(0.2)) {
      try_wires(false);
      continue;
    }
    if (!st.pending_pipes.empty() && r_.chance(0.1)) {
      const int p = st.pending_pipes.back();
      st.pending_pipes.pop_back();
      run_pipeline(p);
      continue;
    }
    if (!st.pending_rams.empty() && r_.chance(0.12)) {
      const int m = st.pending_rams.back();
      st.pending_rams.pop_back();
      ram_accesses(m);
      continue;
    }
    if (k < 55) random_def();
    else if (k < 70 && allow("when")) random_when(r_.range(0, 2));
    else if (k < 85) random_assign();
    else if (k < 92) declare_local();
    else if (k < 95) read_some_object();
    else if (allow("scope") && k < 96) add_scope();
    else random_def();
  }
  for (int c : unticked) tick(c);
  while (!st.pending_pipes.empty()) {
    const int p = st.pending_pipes.back();
    st.pending_pipes.pop_back();
    run_pipeline(p);
  }
  for (int m : st.pending_rams) ram_accesses(m);
  st.pending_rams.clear();
  try_wires(true);

  // Final phase: every plain output and register gets a value; then the stream outputs,
  // whose dependencies are final now that every child input is wired.
  for (int k = 0; k < static_cast<int>(b().objects.size()); ++k) {
    const object o = b().objects[static_cast<std::size_t>(k)];
    if (k == slice_full || k == slice_item) continue;
    if ((o.kind == ok::out && o.role == 0 && !st.assigned.count(k) && r_.chance(0.95)) ||
        (o.kind == ok::reg && !st.assigned.count(k) && r_.chance(0.9))) {
      for (int e = 0; e < std::max(1, o.count); ++e) {
        const int v = r_.chance(0.3) ? random_def() : pick_value([](int) { return true; });
        if (v >= 0) assign(k, o.count ? e : -1, v);
      }
    }
  }
  if (streams) {
    const int in_ready = leaf_of(s_in, 3), out_valid = leaf_of(s_out, 1), out_data = leaf_of(s_out, 2);
    const int in_valid = leaf_of(s_in, 1), in_data = leaf_of(s_in, 2), out_ready = leaf_of(s_out, 3);
    // Values that may drive a ready (no forward dependency) and a valid/data (no backward).
    auto clean_for = [&](int out_leaf) {
      const std::set<int> forbidden = b().objects[static_cast<std::size_t>(out_leaf)].role == 3 ? std::set<int>{in_valid, in_data}
                                                                                               : std::set<int>{out_ready};
      return [this, forbidden](int v) {
        for (int x : expand(s_->vtaint[static_cast<std::size_t>(v)]))
          if (forbidden.count(x)) return false;
        return true;
      };
    };
    auto drive = [&](int leaf, int preferred) {
      const auto ok_fn = clean_for(leaf);
      if (preferred >= 0 && ok_fn(preferred)) {
        assign(leaf, -1, preferred);
        return;
      }
      const int v = pick_value(ok_fn);
      if (v >= 0) assign(leaf, -1, v);
    };
    int pv = -1, pr = -1, pd = -1;
    if (!children.empty()) {
      // The chain's ends are the parent's stream ports.
      if (chain_valid_ >= 0) pv = read_cached(chain_valid_);
      if (chain_data_ >= 0) pd = read_cached(chain_data_);
      if (parent_ready_source_ >= 0) pr = read_cached(parent_ready_source_);
      if (chain_ready_sink_ >= 0) {
        const int v = read_cached(out_ready);
        if (!assign(chain_ready_sink_, -1, v)) assign(chain_ready_sink_, -1, want_bit());
      }
    } else if (pattern == 0 && pipe_results_.count(stream_pipe_)) {
      const auto& ids = pipe_results_.at(stream_pipe_);
      pv = ids[0];
      pr = ids[1];
      pd = ids[2];
    } else if (pattern == 1 && slice_full >= 0) {
      // A register slice: one item between input and output.
      const int full = read(slice_full, -1, 0);
      const int item = read(slice_item, -1, 0);
      const int orr = read_cached(out_ready);
      stmt nf;
      nf.o = op::lnot;
      nf.a = {val(full)};
      stmt rd;
      rd.o = op::lor;
      rd.a = {val(def(nf)), val(orr)};
      pr = def(rd);
      pv = full;
      pd = item;
      const int iv = read_cached(in_valid);
      stmt fire_in;
      fire_in.o = op::land;
      fire_in.a = {val(iv), val(pr)};
      const int fi = def(fire_in);
      stmt fire_out;
      fire_out.o = op::land;
      fire_out.a = {val(full), val(orr)};
      const int fo = def(fire_out);
      stmt w;
      w.kind = sk::when;
      w.conds = {fi, fo};
      w.bodies.resize(2);
      out().push_back(w);
      const std::size_t at = out().size() - 1;
      for (int br = 0; br < 2; ++br) {
        std::vector<stmt> body;
        open(&body, {});
        if (br == 0) {
          assign(slice_item, -1, read_cached(in_data));
          stmt one;
          one.o = op::bor;
          operand c1;
          c1.lit = 1;
          one.a = {val(full), c1};
          assign(slice_full, -1, def(one));
        } else {
          stmt z;
          z.o = op::zero;
          z.target = ty{false, 1, 0, false};
          assign(slice_full, -1, def(z));
        }
        close();
        out()[at].bodies[static_cast<std::size_t>(br)] = std::move(body);
      }
    }
    drive(in_ready, pr);
    drive(out_valid, pv);
    drive(out_data, pd);
  }

  deps_.resize(static_cast<std::size_t>(index) + 1);
  deps_[static_cast<std::size_t>(index)] = dependencies();
  d_.blocks.push_back(std::move(b()));
  if (depth > 0) child_pool_.push_back(index);
  s_ = nullptr;
  return index;
}

}  // namespace

design generate(std::uint64_t seed, const options& o) { return generator(seed, o).run(); }

}  // namespace genfuzz
