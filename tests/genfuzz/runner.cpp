// The main() of executables of random blocks: emits a block's Verilog and port adapter, or
// runs it in the cycle model, the netlist interpreter and (from a plugin) the Verilated RTL.
//
//   <exe> list
//   <exe> emit [NAME] --out-dir DIR [--inject-fault FROM:TO[:N|:all]]   (DIR/all.v, DIR/modules/<module>.v, adapter, netlist)
//   <exe> run [NAME] [--rtl PLUGIN.so] [--cycles N] [--seed S] [--fst FILE] [--expect-mismatch VIEW] [--bench DIR]
//
// `run` prints one line `genfuzz-result: pass|mismatch|exception ...` and exits 0 (pass),
// 1 (mismatch), 3 (an exception: a rule violation, a hierarchy that does not settle) or 2
// (usage). With --expect-mismatch VIEW it exits 0 only if VIEW alone disagrees.
#include <dlfcn.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "hls/netlist.hpp"
#include "hls/rtl_adapter.hpp"
#include "hls/verilog.hpp"
#include "hls/verilog_names.hpp"
#include "tests/genfuzz/entry.hpp"

namespace fs = std::filesystem;

namespace genfuzz {

namespace {
std::vector<entry>& entries() {
  static std::vector<entry> e;
  return e;
}

u128 mask(int w) { return w >= 128 ? ~static_cast<u128>(0) : (static_cast<u128>(1) << w) - 1; }

// Unchanged files keep their time stamps, so the build does not Verilate them again.
void write(const fs::path& p, const std::string& text) {
  if (fs::exists(p)) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream old;
    old << in.rdbuf();
    if (old.str() == text) return;
  }
  std::ofstream out(p, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + p.string());
  out << text;
}

}  // namespace

void add_entry(entry e) { entries().push_back(std::move(e)); }

tailor::tb::stimulus fuzz_stimulus(const std::vector<tailor::tb::port_info>& inputs, std::uint64_t seed) {
  struct port_mode {
    double one;  // 1-bit ports: probability of a 1
    int bias;    // wider ports: 0 uniform, 1 small values, 2 extremes, 3 mixed
  };
  std::mt19937_64 rng(seed * 0x2545F4914F6CDD1Dull + 7);
  std::vector<port_mode> modes;
  const double ones[] = {0.5, 0.8, 0.2, 0.95, 0.7};
  for (std::size_t i = 0; i < inputs.size(); ++i) modes.push_back({ones[rng() % 5], static_cast<int>(rng() % 4)});
  return [inputs, modes, rng](std::uint64_t, std::vector<u128>& in, const std::vector<u128>&) mutable {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const auto& p = inputs[i];
      const u128 m = mask(p.width);
      const u128 random = ((static_cast<u128>(rng()) << 64) | rng()) & m;
      if (p.width == 1) {
        in[i] = static_cast<double>(rng() >> 11) * 0x1p-53 < modes[i].one ? 1 : 0;
        continue;
      }
      const unsigned pick = static_cast<unsigned>(rng() % 16);
      if (pick < 3) continue;  // hold the previous value: equal operands and addresses
      int bias = modes[i].bias == 3 ? static_cast<int>(rng() % 3) : modes[i].bias;
      if (bias == 1) {
        in[i] = random & 7;
      } else if (bias == 2) {
        const u128 top = static_cast<u128>(1) << (p.width - 1);
        const u128 choices[] = {0, 1, m, top, top - 1, m - 1, top + 1};
        in[i] = choices[rng() % 7] & m;
      } else {
        in[i] = random;
      }
    }
  };
}

namespace {

std::string hex_literal(int width, u128 v) {
  const auto hi = static_cast<std::uint64_t>(v >> 64), lo = static_cast<std::uint64_t>(v);
  return hi ? fmt::format("{}'h{:x}{:016x}", width, hi, lo) : fmt::format("{}'h{:x}", width, lo);
}

}  // namespace

void write_bench(const hls::net::design& d, const std::vector<vector_row>& rows, const std::string& dir) {
  const auto& top = d.top();
  const auto names = hls::net::verilog_port_names(top);
  const bool clocked = hls::net::needs_clock(d, top);
  std::string s = "// Replays a genfuzz run on the emitted Verilog: inputs and expected outputs from the cycle model.\n";
  s += "module genfuzz_tb;\n  reg clk = 0;\n  reg rst = 0;\n";
  for (std::size_t i = 0; i < top.inputs.size(); ++i) s += fmt::format("  reg [{}:0] in_{} = 0;\n", top.inputs[i].width - 1, i);
  for (std::size_t i = 0; i < top.outputs.size(); ++i) s += fmt::format("  wire [{}:0] out_{};\n", top.outputs[i].width - 1, i);
  // Differs only where the RTL has a known bit that is not the model's (X is no evidence).
  s += "  function automatic differs(input [127:0] got, input [127:0] want);\n    integer k;\n    begin\n"
       "      differs = 0;\n      for (k = 0; k < 128; k = k + 1)\n"
       "        if ((got[k] === 1'b1 && want[k] === 1'b0) || (got[k] === 1'b0 && want[k] === 1'b1)) differs = 1;\n"
       "    end\n  endfunction\n";
  s += fmt::format("  {} dut (\n", hls::net::verilog_module_name(top));
  std::vector<std::string> conns;
  if (clocked) {
    conns.push_back("    .clk(clk)");
    conns.push_back("    .rst(rst)");
  }
  for (std::size_t i = 0; i < top.inputs.size(); ++i) conns.push_back(fmt::format("    .{}(in_{})", names.inputs[i], i));
  for (std::size_t i = 0; i < top.outputs.size(); ++i) conns.push_back(fmt::format("    .{}(out_{})", names.outputs[i], i));
  for (std::size_t i = 0; i < conns.size(); ++i) s += conns[i] + (i + 1 < conns.size() ? ",\n" : "\n");
  s += "  );\n  initial begin\n";
  for (std::size_t c = 0; c < rows.size(); ++c) {
    const auto& r = rows[c];
    for (std::size_t i = 0; i < r.inputs.size(); ++i) s += fmt::format("    in_{} = {};\n", i, hex_literal(top.inputs[i].width, r.inputs[i]));
    s += "    #1;\n";
    if (!r.reset) {
      for (std::size_t i = 0; i < r.outputs.size(); ++i) {
        const std::string want = hex_literal(top.outputs[i].width, r.outputs[i]);
        s += fmt::format("    if (differs(out_{}, {})) begin $display(\"genfuzz-iverilog: mismatch cycle={} port={} rtl=%h model=%h\", out_{}, {}); $finish; end\n",
                         i, want, c, top.outputs[i].name, i, want);
      }
    }
    s += fmt::format("    rst = {};\n    #1 clk = 1;\n    #1 clk = 0;\n", r.reset ? 1 : 0);
  }
  s += fmt::format("    $display(\"genfuzz-iverilog: pass cycles={}\");\n    $finish;\n  end\nendmodule\n", rows.size());
  fs::create_directories(dir);
  write(fs::path(dir) / "genfuzz_tb.v", s);
}

namespace {

const entry& find_entry(const std::string& name) {
  if (name.empty() && entries().size() == 1) return entries().front();
  for (const auto& e : entries())
    if (e.name == name) return e;
  throw std::invalid_argument("no block named '" + name + "' (try `list`)");
}

// Which view disagrees with the other two at a mismatch (the views are cycle model,
// netlist, Verilated RTL, in that order).
std::string disagreeing(const tailor::tb::mismatch& m) {
  if (m.values.size() == 2) return "netlist";
  const u128 a = m.values[0].second, b = m.values[1].second, c = m.values[2].second;
  if (a == b) return "rtl";
  if (a == c) return "netlist";
  if (b == c) return "model";
  return "all";
}

tailor::tb::view_factory load_plugin(const std::string& path, std::size_t inputs, std::size_t outputs) {
  void* h = dlopen(fs::absolute(path).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) throw std::runtime_error(fmt::format("cannot load {}: {}", path, dlerror()));
  using make_fn = tailor::tb::view* (*)(const char*);
  using count_fn = std::size_t (*)();
  auto make = reinterpret_cast<make_fn>(dlsym(h, "genfuzz_make_rtl_view"));
  auto in = reinterpret_cast<count_fn>(dlsym(h, "genfuzz_rtl_input_count"));
  auto out = reinterpret_cast<count_fn>(dlsym(h, "genfuzz_rtl_output_count"));
  if (!make || !in || !out) throw std::runtime_error(path + " is not a genfuzz RTL plugin");
  if (in() != inputs || out() != outputs) {
    throw std::runtime_error(fmt::format("the RTL plugin has {} inputs and {} outputs, the block {} and {}", in(), out(), inputs, outputs));
  }
  return [make](const std::string& fst) { return std::unique_ptr<tailor::tb::view>(make(fst.c_str())); };
}

int usage() {
  std::cerr << "usage: list | emit [NAME] --out-dir DIR [--inject-fault FROM:TO[:N|:all]] | "
               "run [NAME] [--rtl PLUGIN] [--cycles N] [--seed S] [--fst FILE] [--expect-mismatch VIEW] [--bench DIR]\n";
  return 2;
}

int main_impl(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string mode = argv[1];
  std::string name, out_dir, fault, rtl, fst, expect, bench;
  std::uint64_t cycles = 5000, seed = 1;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--out-dir") out_dir = value();
    else if (a == "--inject-fault") fault = value();
    else if (a == "--rtl") rtl = value();
    else if (a == "--cycles") cycles = std::stoull(value());
    else if (a == "--seed") seed = std::stoull(value());
    else if (a == "--fst") fst = value();
    else if (a == "--expect-mismatch") expect = value();
    else if (a == "--bench") bench = value();
    else if (!a.empty() && a[0] != '-' && name.empty()) name = a;
    else return usage();
  }
  if (mode == "list") {
    for (const auto& e : entries()) fmt::print("{}\n", e.name);
    return 0;
  }
  const entry& e = find_entry(name);
  if (mode == "emit") {
    if (out_dir.empty()) return usage();
    hls::net::design d;
    try {
      d = e.trace();
    } catch (const std::exception& ex) {
      fmt::print("genfuzz-result: exception while tracing: {}\n", ex.what());
      return 3;
    }
    hls::net::emit_options options;
    options.command = "genfuzz (a random block: see its reproducer)";
    if (!fault.empty()) {
      try {
        options.fault = hls::net::parse_injected_fault(fault);
      } catch (const std::invalid_argument& ex) {
        std::cerr << "--inject-fault: " << ex.what() << "\n";
        return usage();
      }
    }
    // One file per module in modules/ (only this block's: scripts/check-verilog reads every
    // file in the folder), and all of them in all.v for Verilator.
    const fs::path modules_dir = fs::path(out_dir) / "modules";
    fs::create_directories(modules_dir);
    for (const auto& old : fs::directory_iterator(modules_dir)) fs::remove(old.path());
    std::vector<hls::net::emitted_file> files;
    try {
      files = hls::net::emit_verilog(d, options);
    } catch (const std::exception& ex) {
      fmt::print("genfuzz-result: exception while emitting: {}\n", ex.what());
      return 3;
    }
    std::string all, list;
    for (const auto& f : files) {
      write(modules_dir / f.file_name, f.text);
      all += f.text + "\n";
      list += f.file_name + "\n";
    }
    write(fs::path(out_dir) / "all.v", all);
    write(modules_dir / "modules.txt", list);
    write(fs::path(out_dir) / "netlist.txt", hls::net::to_text(d));
    write(fs::path(out_dir) / "Vgenfuzz_adapter.hpp", hls::net::emit_rtl_adapter(d, "Vgenfuzz", "Vgenfuzz_adapter"));
    return 0;
  }
  if (mode == "run") {
    run_request r;
    r.cycles = cycles;
    r.seed = seed;
    r.fst = fst;
    r.bench = bench;
    tailor::tb::cosim_result result;
    try {
      if (!rtl.empty()) {
        const auto d = e.trace();
        r.rtl = load_plugin(rtl, d.top().inputs.size(), d.top().outputs.size());
      }
      result = e.run(r);
    } catch (const std::exception& ex) {
      std::string what = ex.what();
      for (auto& c : what)
        if (c == '\n') c = ' ';
      fmt::print("genfuzz-result: exception {}\n", what);
      return 3;
    }
    if (result.passed()) {
      fmt::print("genfuzz-result: pass cycles={} views={}\n", result.cycles, result.views);
      return expect.empty() ? 0 : 1;
    }
    const auto& m = result.mismatches.front();
    const std::string who = disagreeing(m);
    fmt::print("genfuzz-result: mismatch cycle={} port={} disagree={} views={}\n", m.cycle, m.port, who, result.views);
    fmt::print("{}", result.report());
    if (!expect.empty()) return who == expect ? 0 : 1;
    return 1;
  }
  return usage();
}

}  // namespace

}  // namespace genfuzz

int main(int argc, char** argv) {
  try {
    return genfuzz::main_impl(argc, argv);
  } catch (const std::exception& ex) {
    std::cerr << "genfuzz runner: " << ex.what() << "\n";
    return 2;
  }
}
