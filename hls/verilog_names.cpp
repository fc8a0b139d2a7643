// Legal, collision-free Verilog names for everything the emitter prints.
#include "hls/verilog_names.hpp"

#include <fmt/format.h>

#include <cctype>
#include <unordered_set>

namespace hls::net {

namespace {

const std::unordered_set<std::string_view>& reserved_words() {
  static const std::unordered_set<std::string_view> words = {
      // IEEE 1800-2017 (SystemVerilog) keywords, Annex B; they include every Verilog-2005 one.
      "accept_on", "alias", "always", "always_comb", "always_ff", "always_latch", "and", "assert", "assign",
      "assume", "automatic", "before", "begin", "bind", "bins", "binsof", "bit", "break", "buf", "bufif0",
      "bufif1", "byte", "case", "casex", "casez", "cell", "chandle", "checker", "class", "clocking", "cmos",
      "config", "const", "constraint", "context", "continue", "cover", "covergroup", "coverpoint", "cross",
      "deassign", "default", "defparam", "design", "disable", "dist", "do", "edge", "else", "end", "endcase",
      "endchecker", "endclass", "endclocking", "endconfig", "endfunction", "endgenerate", "endgroup",
      "endinterface", "endmodule", "endpackage", "endprimitive", "endprogram", "endproperty", "endspecify",
      "endsequence", "endtable", "endtask", "enum", "event", "eventually", "expect", "export", "extends",
      "extern", "final", "first_match", "for", "force", "foreach", "forever", "fork", "forkjoin", "function",
      "generate", "genvar", "global", "highz0", "highz1", "if", "iff", "ifnone", "ignore_bins", "illegal_bins",
      "implements", "implies", "import", "incdir", "include", "initial", "inout", "input", "inside", "instance",
      "int", "integer", "interconnect", "interface", "intersect", "join", "join_any", "join_none", "large", "let",
      "liblist", "library", "local", "localparam", "logic", "longint", "macromodule", "matches", "medium",
      "modport", "module", "nand", "negedge", "nettype", "new", "nexttime", "nmos", "nor", "noshowcancelled",
      "not", "notif0", "notif1", "null", "or", "output", "package", "packed", "parameter", "pmos", "posedge",
      "primitive", "priority", "program", "property", "protected", "pull0", "pull1", "pulldown", "pullup",
      "pulsestyle_ondetect", "pulsestyle_onevent", "pure", "rand", "randc", "randcase", "randsequence", "rcmos",
      "real", "realtime", "ref", "reg", "reject_on", "release", "repeat", "restrict", "return", "rnmos", "rpmos",
      "rtran", "rtranif0", "rtranif1", "s_always", "s_eventually", "s_nexttime", "s_until", "s_until_with",
      "scalared", "sequence", "shortint", "shortreal", "showcancelled", "signed", "small", "soft", "solve",
      "specify", "specparam", "static", "string", "strong", "strong0", "strong1", "struct", "super", "supply0",
      "supply1", "sync_accept_on", "sync_reject_on", "table", "tagged", "task", "this", "throughout", "time",
      "timeprecision", "timeunit", "tran", "tranif0", "tranif1", "tri", "tri0", "tri1", "triand", "trior",
      "trireg", "type", "typedef", "union", "unique", "unique0", "unsigned", "until", "until_with", "untyped",
      "use", "uwire", "var", "vectored", "virtual", "void", "wait", "wait_order", "wand", "weak", "weak0",
      "weak1", "while", "wildcard", "wire", "with", "within", "wor", "xnor", "xor",
      // C++20 keywords and alternative tokens: a port is a member of the Verilated class.
      "alignas", "alignof", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "catch", "char", "char8_t",
      "char16_t", "char32_t", "compl", "concept", "consteval", "constexpr", "constinit", "const_cast",
      "co_await", "co_return", "co_yield", "decltype", "delete", "double", "dynamic_cast", "explicit", "false",
      "float", "friend", "goto", "inline", "long", "mutable", "namespace", "noexcept", "not_eq", "nullptr",
      "operator", "or_eq", "private", "public", "register", "reinterpret_cast", "requires", "short", "sizeof",
      "static_assert", "static_cast", "switch", "template", "thread_local", "throw", "true", "try", "typeid",
      "typename", "using", "volatile", "wchar_t", "xor_eq",
      // Words Verilator 5 renames in its C++ (__SYM__<word>, warning SYMRSVDWORD).
      "NULL", "abort", "atomic_cancel", "atomic_commit", "atomic_noexcept", "bit_vector", "cdecl", "complex",
      "const_iterator", "const_reference", "deque", "far", "huge", "interrupt", "iterator", "list", "map",
      "near", "override", "pascal", "queue", "reference", "set", "stack", "synchronized", "transaction_safe",
      "transaction_safe_dynamic", "type_info", "uint8_t", "uint16_t", "uint32_t", "vector", "sc_clock", "sc_in",
      "sc_inout", "sc_out", "sc_signal", "sensitive", "sensitive_neg", "sensitive_pos",
      // Members of the Verilated model class (--cc, Verilator 5), its VerilatedModel base and
      // its root class's VerilatedModule base: a top port is a data member of the model class
      // beside them, and a clash does not compile. Later versions' members too (prepareClone,
      // atClone), so that a Verilator upgrade does not break a design.
      "atClone", "contextp", "eval", "eval_end_step", "eval_step", "eventsPending", "hierName", "modelName",
      "name", "nextTimeSlot", "prepareClone", "rootp", "threads", "trace", "traceConfig", "vlSymsp",
      // The clock and reset of every clocked module, and the emitter's lint sink (a module
      // named _unused would hold a signal of its own name).
      "clk", "rst", "_unused"};
  return words;
}

}  // namespace

bool is_reserved_name(std::string_view name) { return reserved_words().count(name) != 0; }

std::string legal_name(std::string_view raw) {
  std::string s;
  for (char c : raw) {
    const char legal = (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
    if (legal == '_' && !s.empty() && s.back() == '_') continue;
    s += legal;
  }
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "n_" + s;
  if (s == "_") s = "n_";
  if (is_reserved_name(s)) s += '_';
  return s;
}

std::string name_claims::claim(std::string_view wanted, const std::set<std::string>& avoid) {
  const std::string base = legal_name(wanted);
  std::string s = base;
  // base ends in '_' after escaping: `reg_2`, not `reg__2` (which Verilator would encode).
  const std::string stem = base.back() == '_' ? base : base + "_";
  for (int k = 2; taken_.count(s) || avoid.count(s); ++k) s = fmt::format("{}{}", stem, k);
  taken_.insert(s);
  return s;
}

port_names verilog_port_names(const module& m) {
  name_claims names({verilog_module_name(m)});
  port_names out;
  for (const auto& p : m.inputs) out.inputs.push_back(names.claim(p.name));
  for (const auto& p : m.outputs) out.outputs.push_back(names.claim(p.name));
  return out;
}

std::string verilog_module_name(const module& m) { return legal_name(m.name); }

}  // namespace hls::net
