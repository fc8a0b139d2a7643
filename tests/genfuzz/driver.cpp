// genfuzz: fuzzes the generator with random blocks. Each block is written as C++, compiled
// against the built libraries, emitted, linted, synthesised, Verilated and co-simulated in
// three views; a failure is shrunk to a minimal reproducer (docs/cosim.md, "Fuzzing").
//
//   genfuzz write --seed N --out FILE.cpp [--graph FILE.json] [--size S] [--depth D] [--avoid TAGS]
//   genfuzz run [--seeds A-B | --count N] [--minutes M] [--out DIR] [--cycles N] [--avoid TAGS] ...
//   genfuzz replay FILE.cpp [--cycles N]
//   genfuzz shrink DIR/graph.json [--out DIR]
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

#include "tests/genfuzz/block_gen.hpp"

namespace fs = std::filesystem;

namespace {

using clock_type = std::chrono::steady_clock;

double since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void write_text(const fs::path& p, const std::string& text) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + p.string());
  out << text;
}

std::string quote(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

// Runs a command with a time limit, its output into `log`; returns its exit status (124: timeout).
int run(const std::vector<std::string>& argv, const fs::path& log, int timeout_s) {
  std::string cmd = fmt::format("timeout -k 5 {} ", timeout_s);
  for (const auto& a : argv) cmd += quote(a) + " ";
  cmd += "> " + quote(log.string()) + " 2>&1";
  const int status = std::system(cmd.c_str());
  if (status == -1) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// The build: where the libraries, the compiler and Verilator are (from CMake).
struct toolchain {
  std::string source = GENFUZZ_SOURCE_DIR;
  std::string cxx = GENFUZZ_CXX;
  std::string ccache = GENFUZZ_CCACHE;
  std::string verilator = GENFUZZ_VERILATOR;
  std::string verilator_include = GENFUZZ_VERILATOR_INCLUDE;
  std::string verilated_pic = GENFUZZ_VERILATED_PIC;
  std::string libs = GENFUZZ_LIBS;  // '|'-separated
  std::string iverilog = GENFUZZ_IVERILOG;
  std::string vvp = GENFUZZ_VVP;
  std::string self;
  std::vector<std::string> compiler() const {
    if (ccache.empty()) return {cxx};
    return {ccache, cxx};
  }
  std::vector<std::string> lib_list() const {
    std::vector<std::string> v;
    std::stringstream ss(libs);
    for (std::string x; std::getline(ss, x, '|');)
      if (!x.empty()) v.push_back(x);
    return v;
  }
};

// ---- one block through every step ----

struct outcome {
  std::string cls = "pass";  // or the failure class
  std::string signature;     // class and a normalised first error, to tell bugs apart
  std::string detail;        // the failure's output, shortened
  std::string port;          // a mismatch: the first port that differs
  std::uint64_t cycles = 0;
  std::vector<std::string> also;  // further failures of the same block (class: signature)
  std::map<std::string, double> seconds;
  bool failed() const { return cls != "pass"; }
};

// Which steps a check needs: everything, or only those that show one kind of failure.
struct steps {
  bool check_verilog = true;
  bool verilate = true;
  bool cosim = true;
  bool iverilog = true;  // a second opinion on an RTL mismatch
};

// First lines of a log that say what went wrong.
std::string excerpt(const std::string& log, const std::vector<std::string>& keys, std::size_t max_lines = 12) {
  std::stringstream ss(log);
  std::string out;
  std::size_t n = 0;
  for (std::string line; std::getline(ss, line) && n < max_lines;) {
    bool hit = keys.empty();
    for (const auto& k : keys) hit = hit || line.find(k) != std::string::npos;
    if (hit) {
      out += line.substr(0, 400) + "\n";
      ++n;
    }
  }
  return out;
}

// The first error of a log with paths, numbers and generated identifiers taken out.
std::string normalise(const std::string& line) {
  std::string s = line;
  s = std::regex_replace(s, std::regex(R"([^ ]*/)"), "");
  s = std::regex_replace(s, std::regex(R"(\b[vlrmpcios]\d+\b)"), "#");
  s = std::regex_replace(s, std::regex(R"(\d+)"), "N");
  s = std::regex_replace(s, std::regex(R"('[^']*')"), "'…'");
  return s.substr(0, 160);
}
std::string first_line(const std::string& log, const std::vector<std::string>& keys) {
  const std::string e = excerpt(log, keys, 1);
  return e.empty() ? std::string("(no message)") : e.substr(0, e.size() - 1);
}

class pipeline_runner {
 public:
  explicit pipeline_runner(toolchain t) : t_(std::move(t)) {}

  outcome evaluate(const fs::path& work, const std::string& source, std::uint64_t cycles, std::uint64_t stim_seed,
                   const steps& st, const std::string& opt = "-O1") const {
    outcome o;
    fs::remove_all(work);
    fs::create_directories(work);
    write_text(work / "block.cpp", source);
    auto t0 = clock_type::now();
    // 1. The block's C++, against the built libraries.
    std::vector<std::string> cc = t_.compiler();
    for (const auto& a : {std::string("-std=gnu++20"), opt, std::string("-w"), "-I" + t_.source, std::string("-o"),
                          (work / "block").string(), (work / "block.cpp").string()})
      cc.push_back(a);
    for (const auto& l : t_.lib_list()) cc.push_back(l);
    cc.push_back("-ldl");
    int rc = run(cc, work / "compile.log", 900);
    o.seconds["compile"] = since(t0);
    if (rc != 0) {
      const std::string log = read_text(work / "compile.log");
      o.cls = rc == 124 ? "timeout-compile" : "compile";
      o.detail = excerpt(log, {"error", "static assertion"});
      o.signature = o.cls + ": " + normalise(first_line(log, {"error"}));
      return o;
    }
    // 2. Trace and emit.
    t0 = clock_type::now();
    rc = run({(work / "block").string(), "emit", "--out-dir", (work / "v").string()}, work / "emit.log", 300);
    o.seconds["emit"] = since(t0);
    if (rc != 0) {
      const std::string log = read_text(work / "emit.log");
      o.cls = rc == 124 ? "timeout-emit" : "trace";
      o.detail = excerpt(log, {});
      o.signature = o.cls + ": " + normalise(first_line(log, {}));
      return o;
    }
    std::vector<std::string> modules;
    {
      std::stringstream ss(read_text(work / "v" / "modules" / "modules.txt"));
      for (std::string m; std::getline(ss, m);)
        if (!m.empty()) modules.push_back(m);
    }
    auto add_failure = [&](const std::string& cls, const std::string& sig, const std::string& detail) {
      if (!o.failed() || rank(cls) < rank(o.cls)) {
        if (o.failed()) o.also.push_back(o.signature);
        o.cls = cls;
        o.signature = sig;
        o.detail = detail;
      } else {
        o.also.push_back(sig);
      }
    };
    // 3. Lint and Yosys, module by module, as the shipped Verilog is checked.
    if (st.check_verilog) {
      t0 = clock_type::now();
      for (const auto& m : modules) {
        const fs::path log = work / ("check-" + m + ".log");
        rc = run({t_.source + "/scripts/check-verilog", (work / "v" / "modules" / m).string()}, log, 600);
        if (rc == 0) continue;
        const std::string text = read_text(log);
        // check-verilog exits 1 after both steps passed when Yosys lists no cells.
        if (rc == 1 && text.find("passes synth_ice40 and check -assert") != std::string::npos) continue;
        const bool linted = text.find("lint: ") != std::string::npos;
        const std::string cls = rc == 124 ? "timeout-check" : (linted ? "yosys" : "lint");
        const std::string first = linted ? first_line(text, {"ERROR", "rror"}) : first_line(text, {"%Warning", "%Error"});
        add_failure(cls, cls + ": " + normalise(first), fmt::format("{}:\n{}", m, excerpt(text, linted ? std::vector<std::string>{"ERROR", "rror", "arning"} : std::vector<std::string>{"%Warning", "%Error", "..."})));
      }
      o.seconds["check"] = since(t0);
    }
    // 4. Verilator and the RTL plugin.
    bool have_rtl = false;
    if (st.verilate) {
      t0 = clock_type::now();
      std::string makeflags = "OPT_FAST=-O1 OPT_SLOW=-O0";
      if (!t_.ccache.empty()) makeflags += " OBJCACHE=" + t_.ccache;
      // -Wno-fatal: a warning (which stops the project's own Verilator builds) is a failure,
      // but the model is still built and co-simulated, so the block can show other bugs.
      rc = run({t_.verilator, "--cc", "--build", "-j", "1", "--trace-fst", "-Wno-fatal", "--prefix", "Vgenfuzz", "--Mdir",
                (work / "obj").string(), "-CFLAGS", "-fPIC", "-MAKEFLAGS", makeflags, (work / "v" / "all.v").string()},
               work / "verilate.log", 900);
      o.seconds["verilate"] = since(t0);
      const std::string vlog = read_text(work / "verilate.log");
      if (rc == 0 && vlog.find("%Warning") != std::string::npos) {
        add_failure("verilate", "verilate: " + normalise(first_line(vlog, {"%Warning"})), excerpt(vlog, {"%Warning"}));
      }
      if (rc != 0) {
        const std::string cls = rc == 124 ? "timeout-verilate" : "verilate";
        add_failure(cls, cls + ": " + normalise(first_line(vlog, {"%Error", "%Warning", "error:"})), excerpt(vlog, {"%Error", "%Warning", "error:"}));
      } else {
        t0 = clock_type::now();
        std::vector<std::string> pc = t_.compiler();
        for (const auto& a : {std::string("-std=gnu++20"), std::string("-O1"), std::string("-w"), std::string("-shared"), std::string("-fPIC"),
                              "-I" + t_.source, "-I" + (work / "v").string(), "-I" + (work / "obj").string(), "-I" + t_.verilator_include,
                              "-I" + t_.verilator_include + "/vltstd", std::string("-DVM_COVERAGE=0"), std::string("-DVM_SC=0"),
                              std::string("-DVM_TRACE=1"), std::string("-DVM_TRACE_FST=1"), std::string("-DVM_TRACE_VCD=0"),
                              t_.source + "/tests/genfuzz/rtl_plugin.cpp", (work / "obj" / "Vgenfuzz__ALL.a").string(), t_.verilated_pic,
                              std::string("-lz"), std::string("-pthread"), std::string("-o"), (work / "rtl.so").string()})
          pc.push_back(a);
        rc = run(pc, work / "plugin.log", 900);
        o.seconds["plugin"] = since(t0);
        if (rc != 0) {
          const std::string log = read_text(work / "plugin.log");
          add_failure("plugin", "plugin: " + normalise(first_line(log, {"error"})), excerpt(log, {"error"}));
        } else {
          have_rtl = true;
        }
      }
    }
    // 5. Co-simulation: three views (two when the RTL could not be built).
    if (st.cosim) {
      t0 = clock_type::now();
      std::vector<std::string> cmd{(work / "block").string(), "run", "--cycles", std::to_string(cycles), "--seed", std::to_string(stim_seed)};
      if (have_rtl) {
        cmd.push_back("--rtl");
        cmd.push_back((work / "rtl.so").string());
        cmd.push_back("--fst");
        cmd.push_back((work / "mismatch.fst").string());
      }
      rc = run(cmd, work / "run.log", 600);
      o.seconds["cosim"] = since(t0);
      const std::string log = read_text(work / "run.log");
      const std::string result = first_line(log, {"genfuzz-result:"});
      std::smatch m;
      if (rc == 0 && std::regex_search(result, m, std::regex(R"(cycles=(\d+))"))) {
        o.cycles = std::stoull(m[1]);
      } else if (rc == 1 && std::regex_search(result, m, std::regex(R"(cycle=(\d+) port=(.*) disagree=(\w+) views=(\d))"))) {
        o.cycles = std::stoull(m[1]);
        const std::string views = m[4];
        std::string who = views == "2" ? std::string("model-vs-netlist") : std::string(m[3]);
        std::string detail = log.substr(0, 3000);
        o.port = m[2];
        if (who == "rtl" && st.iverilog) {
          // A second simulator on the same Verilog: Verilator's own bugs look like emitter bugs.
          const std::string second = iverilog_opinion(work, cmd);
          detail += "\niverilog on the same Verilog and stimulus: " + second + "\n";
          if (second.rfind("pass", 0) == 0) who = "rtl-verilator-only";
        }
        add_failure("mismatch-" + who, "mismatch-" + who, detail);
      } else {
        const std::string cls = rc == 124 ? "timeout-cosim" : "exception";
        add_failure(cls, cls + ": " + normalise(result), log.substr(0, 2000));
      }
    }
    return o;
  }

  // Reruns the co-simulation recording a testbench and runs it under iverilog: "pass ...",
  // "mismatch ..." or why it could not run.
  std::string iverilog_opinion(const fs::path& work, std::vector<std::string> cmd) const {
    if (t_.iverilog.empty()) return "not run (no iverilog)";
    cmd.push_back("--bench");
    cmd.push_back((work / "bench").string());
    run(cmd, work / "bench.log", 600);
    if (!fs::exists(work / "bench" / "genfuzz_tb.v")) return "not run (no testbench)";
    if (run({t_.iverilog, "-g2005", "-o", (work / "bench" / "sim").string(), (work / "bench" / "genfuzz_tb.v").string(),
             (work / "v" / "all.v").string()},
            work / "iverilog.log", 600) != 0)
      return "not run (iverilog cannot compile it: " + first_line(read_text(work / "iverilog.log"), {}) + ")";
    run({t_.vvp, (work / "bench" / "sim").string()}, work / "vvp.log", 600);
    const std::string line = first_line(read_text(work / "vvp.log"), {"genfuzz-iverilog:"});
    const auto at = line.find("genfuzz-iverilog: ");
    return at == std::string::npos ? "no result" : line.substr(at + 18);
  }

  // More serious failures first: wrong results, then what stops a build, then lint.
  static int rank(const std::string& cls) {
    if (cls.rfind("mismatch", 0) == 0) return 0;
    if (cls == "exception") return 1;
    if (cls == "verilate" || cls == "plugin") return 2;
    if (cls == "lint") return 3;
    if (cls == "yosys") return 4;
    return 5;
  }

  const toolchain& tools() const { return t_; }

 private:
  toolchain t_;
};

// The steps that show a failure of this class (cheaper checks while shrinking).
steps steps_for(const std::string& cls) {
  steps s;
  if (cls == "mismatch-model-vs-netlist" || cls == "exception") {
    s.check_verilog = false;
    s.verilate = false;
  } else if (cls.rfind("mismatch", 0) == 0) {
    s.check_verilog = false;
    s.iverilog = cls == "mismatch-rtl-verilator-only";
  } else if (cls == "lint" || cls == "yosys") {
    s.verilate = false;
    s.cosim = false;
  } else if (cls == "verilate" || cls == "plugin") {
    s.check_verilog = false;
    s.cosim = false;
  } else {
    s = {false, false, false, false};
  }
  return s;
}

// Whether an outcome shows the failure being shrunk. A mismatch found without the RTL
// (model against netlist) stands for a mismatch of the model or of the netlist.
bool same_failure(const outcome& o, const std::string& signature) {
  if (signature == "mismatch-model" || signature == "mismatch-netlist") {
    return o.signature == signature || o.signature == "mismatch-model-vs-netlist";
  }
  if (o.signature == signature) return true;
  for (const auto& a : o.also)
    if (a == signature) return true;
  return false;
}

std::string source_of(const genfuzz::design& d, const std::string& name) {
  return genfuzz::write_source(d, fmt::format("genfuzz_s{}", d.seed), name);
}

struct shrink_result {
  genfuzz::design design;
  outcome last;
  int tries = 0, accepted = 0;
  double seconds = 0;
};

// Greedy shrinking: each candidate that still fails the same way replaces the design.
shrink_result shrink(const pipeline_runner& p, const fs::path& work, genfuzz::design d, const outcome& original,
                     std::uint64_t cycles, std::uint64_t stim_seed, double budget_s, int max_tries) {
  const auto start = clock_type::now();
  shrink_result r{d, original, 0, 0, 0};
  std::string signature = original.signature;
  std::string port = original.port;
  // Mismatches between the model and the netlist shrink without Verilator.
  const std::string cls = (original.cls == "mismatch-model" || original.cls == "mismatch-netlist") ? "mismatch-model-vs-netlist" : original.cls;
  const steps st = steps_for(cls);
  // -O0 compiles in about two thirds of the time; a failure that needs the optimiser
  // (undefined behaviour in the value domain) is shrunk at -O1.
  std::string opt = "-O0";
  if (!same_failure(p.evaluate(work, source_of(d, "shrunk"), cycles, stim_seed, st, opt), signature)) opt = "-O1";
  fmt::print("    shrinking {} at {}\n", signature, opt);
  bool progress = true;
  while (progress && since(start) < budget_s && r.tries < max_tries) {
    progress = false;
    for (std::size_t k = 0; since(start) < budget_s && r.tries < max_tries; ++k) {
      auto cand = genfuzz::shrink_candidate(r.design, k, port);
      if (!cand) break;
      if (genfuzz::size_of(*cand) >= genfuzz::size_of(r.design)) continue;
      ++r.tries;
      const outcome o = p.evaluate(work, source_of(*cand, "shrunk"), cycles, stim_seed, st, opt);
      if (same_failure(o, signature)) {
        r.design = std::move(*cand);
        r.last = o;
        ++r.accepted;
        progress = true;
        if (!o.port.empty()) port = o.port;
        fmt::print("    shrink: {} tries, {} kept, size {}\n", r.tries, r.accepted, genfuzz::size_of(r.design));
        std::fflush(stdout);
        // The list of candidates changed: carry on from the same position.
        if (k > 0) --k;
      }
    }
  }
  r.seconds = since(start);
  return r;
}

// ---- reproducers ----

void write_reproducer(const fs::path& dir_in, const toolchain& t, const genfuzz::design& original, const genfuzz::design& shrunk,
                      const outcome& first, const outcome& last, const fs::path& last_work) {
  fs::create_directories(dir_in);
  const fs::path dir = fs::canonical(dir_in);
  write_text(dir / "original.cpp", source_of(original, "original"));
  write_text(dir / "original.json", genfuzz::to_json(original).dump(1));
  write_text(dir / "block.cpp", source_of(shrunk, "reproducer"));
  write_text(dir / "graph.json", genfuzz::to_json(shrunk).dump(1));
  std::string report = fmt::format(
      "failure: {}\nsignature: {}\nseed: {}\n\nfirst seen (original block, {}):\n{}\n\nshrunk block ({}):\n{}\n",
      first.cls, first.signature, original.seed, genfuzz::describe(original), first.detail, genfuzz::describe(shrunk), last.detail);
  if (!first.also.empty()) {
    report += "\nother failures of the original block:\n";
    for (const auto& a : first.also) report += "  " + a + "\n";
  }
  report += fmt::format("\nrerun: {} replay {}\n", t.self, (dir / "block.cpp").string());
  write_text(dir / "report.txt", report);
  write_text(dir / "run.sh", fmt::format("#!/bin/sh\n# Reruns this reproducer through every step (compile, emit, lint, Yosys, Verilator, three views).\n"
                                         "exec {} replay \"$(dirname \"$0\")/block.cpp\" \"$@\"\n",
                                         t.self));
  fs::permissions(dir / "run.sh", fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  // The emitted Verilog and netlist of the shrunk block, to read beside the source.
  if (fs::exists(last_work / "v")) fs::copy(last_work / "v", dir / "v", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  for (const char* log : {"run.log", "compile.log", "verilate.log", "plugin.log"})
    if (fs::exists(last_work / log)) fs::copy_file(last_work / log, dir / log, fs::copy_options::overwrite_existing);
}

// ---- commands ----

genfuzz::options parse_gen_options(std::map<std::string, std::string>& a) {
  genfuzz::options o;
  if (a.count("size")) o.size = std::stoi(a["size"]);
  if (a.count("depth")) o.max_depth = std::stoi(a["depth"]);
  if (a.count("avoid")) {
    std::stringstream ss(a["avoid"]);
    for (std::string t; std::getline(ss, t, ',');) {
      if (t.empty()) continue;
      if (std::find(genfuzz::feature_tags().begin(), genfuzz::feature_tags().end(), t) == genfuzz::feature_tags().end())
        throw std::invalid_argument("unknown feature '" + t + "'");
      o.avoid.insert(t);
    }
  }
  return o;
}

int cmd_write(std::map<std::string, std::string>& a) {
  const auto o = parse_gen_options(a);
  const std::uint64_t seed = std::stoull(a.at("seed"));
  const auto d = genfuzz::generate(seed, o);
  const std::string name = a.count("entry") ? a["entry"] : std::to_string(seed);
  const std::string text = source_of(d, name);
  // Unchanged text keeps its time stamp (no rebuild).
  if (!fs::exists(a.at("out")) || read_text(a.at("out")) != text) write_text(a.at("out"), text);
  if (a.count("graph")) write_text(a["graph"], genfuzz::to_json(d).dump(1));
  fmt::print("{}: {}\n", a.at("out"), genfuzz::describe(d));
  return 0;
}

void print_outcome(const outcome& o) {
  fmt::print("{}{}\n", o.cls, o.port.empty() ? "" : " (port " + o.port + ")");
  std::string times;
  for (const auto& [step, sec] : o.seconds) times += fmt::format(" {} {:.1f} s", step, sec);
  fmt::print("steps:{}\n", times);
  if (o.failed()) fmt::print("{}\n", o.detail);
  for (const auto& x : o.also) fmt::print("also: {}\n", x);
}

int cmd_replay(const toolchain& t, std::map<std::string, std::string>& a, const std::string& file) {
  const pipeline_runner p(t);
  const fs::path work = a.count("out") ? fs::path(a["out"]) : fs::temp_directory_path() / fmt::format("genfuzz-replay-{}", getpid());
  const std::uint64_t cycles = a.count("cycles") ? std::stoull(a["cycles"]) : 5000;
  const std::string source = read_text(file);
  // The stimulus of the run that found the block: its seed, from the source's first line.
  std::uint64_t stim_seed = 1;
  std::smatch m;
  if (std::regex_search(source, m, std::regex(R"(genfuzz, seed (\d+))"))) stim_seed = std::stoull(m[1]);
  if (a.count("stim-seed")) stim_seed = std::stoull(a["stim-seed"]);
  const outcome o = p.evaluate(work, source, cycles, stim_seed, steps{});
  print_outcome(o);
  fmt::print("work folder: {}\n", work.string());
  return o.failed() ? 1 : 0;
}

struct run_stats {
  int blocks = 0;
  std::uint64_t cycles = 0;
  std::map<std::string, int> by_class;
  std::map<std::string, int> by_signature;
  std::vector<std::string> reproducers;
  double seconds = 0;
};

std::string summary_text(const run_stats& s) {
  std::string r = fmt::format("blocks tried: {}\ncycles simulated: {}\nwall time: {:.0f} s\n", s.blocks, s.cycles, s.seconds);
  int failures = 0;
  for (const auto& [k, n] : s.by_class) failures += k == "pass" ? 0 : n;
  r += fmt::format("blocks that passed: {}\nblocks that failed: {}\n", s.by_class.count("pass") ? s.by_class.at("pass") : 0, failures);
  for (const auto& [k, n] : s.by_class)
    if (k != "pass") r += fmt::format("  {}: {}\n", k, n);
  r += "distinct failures (signature: blocks):\n";
  for (const auto& [k, n] : s.by_signature) r += fmt::format("  {}: {}\n", k, n);
  r += "reproducers:\n";
  for (const auto& x : s.reproducers) r += "  " + x + "\n";
  return r;
}

int cmd_run(const toolchain& t, std::map<std::string, std::string>& a) {
  const pipeline_runner p(t);
  auto gen = parse_gen_options(a);
  const bool random_size = !a.count("size");
  const fs::path out = a.count("out") ? fs::path(a["out"]) : fs::path("genfuzz-out");
  const std::uint64_t cycles = a.count("cycles") ? std::stoull(a["cycles"]) : 5000;
  std::uint64_t first = 1, last = UINT64_MAX;
  if (a.count("seeds")) {
    const auto dash = a["seeds"].find('-');
    first = std::stoull(a["seeds"].substr(0, dash));
    last = dash == std::string::npos ? first : std::stoull(a["seeds"].substr(dash + 1));
  }
  const int count = a.count("count") ? std::stoi(a["count"]) : -1;
  const double minutes = a.count("minutes") ? std::stod(a["minutes"]) : -1;
  const double shrink_minutes = a.count("shrink-minutes") ? std::stod(a["shrink-minutes"]) : 12;
  const int max_shrinks = a.count("max-shrinks-per-signature") ? std::stoi(a["max-shrinks-per-signature"]) : 1;
  const bool no_shrink = a.count("no-shrink") > 0;
  const bool keep = a.count("keep-work") > 0;
  fs::create_directories(out);
  const auto start = clock_type::now();
  run_stats s;
  std::ofstream log(out / "log.txt", std::ios::app);
  fmt::print("genfuzz: seeds from {}, {} cycles per block, output in {}\n", first, cycles, out.string());
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    if (count >= 0 && s.blocks >= count) break;
    if (minutes >= 0 && since(start) > minutes * 60) break;
    auto o = gen;
    if (random_size) o.size = 1 + static_cast<int>((seed * 2654435761u) % 5);
    const genfuzz::design d = genfuzz::generate(seed, o);
    const fs::path work = out / "work" / std::to_string(seed);
    const auto t0 = clock_type::now();
    const outcome r = p.evaluate(work, source_of(d, std::to_string(seed)), cycles, seed, steps{});
    ++s.blocks;
    s.cycles += r.cycles;
    ++s.by_class[r.cls];
    std::string line = fmt::format("[{:4}] seed {} size {}: {} {:.0f} s", s.blocks, seed, o.size, r.cls, since(t0));
    if (!r.port.empty()) line += " port " + r.port;
    if (r.failed()) line += "  " + r.signature;
    for (const auto& x : r.also) line += "  also " + x;
    fmt::print("{}\n", line);
    std::fflush(stdout);
    log << line << "\n";
    log.flush();
    if (r.failed()) {
      ++s.by_signature[r.signature];
      for (const auto& x : r.also) ++s.by_signature[x];
      const int seen = s.by_signature[r.signature];
      const fs::path dir = out / "failures" / fmt::format("{}-seed{}", r.cls, seed);
      if (!no_shrink && seen <= max_shrinks) {
        const auto sr = shrink(p, out / "work" / "shrink", d, r, cycles, seed, shrink_minutes * 60, 400);
        // The shrunk block, rechecked through every step, is the reproducer.
        const outcome final_outcome = p.evaluate(out / "work" / "shrink", source_of(sr.design, "reproducer"), cycles, seed, steps{});
        write_reproducer(dir, t, d, sr.design, r, final_outcome, out / "work" / "shrink");
        fmt::print("    reproducer {} ({} tries, {:.0f} s; size {} -> {}; rechecked: {})\n", dir.string(), sr.tries, sr.seconds,
                   genfuzz::size_of(d), genfuzz::size_of(sr.design), final_outcome.signature.empty() ? "pass" : final_outcome.signature);
        s.reproducers.push_back(dir.string() + "  " + r.signature);
      } else {
        write_reproducer(dir, t, d, d, r, r, work);
        s.reproducers.push_back(dir.string() + "  " + r.signature + " (not shrunk)");
      }
    }
    if (!keep) fs::remove_all(work);
    s.seconds = since(start);
    if (s.blocks % 10 == 0) write_text(out / "summary.txt", summary_text(s));
  }
  s.seconds = since(start);
  const std::string summary = summary_text(s);
  write_text(out / "summary.txt", summary);
  fmt::print("\n{}", summary);
  return 0;
}

int cmd_shrink(const toolchain& t, std::map<std::string, std::string>& a, const std::string& file) {
  const pipeline_runner p(t);
  const genfuzz::design d = genfuzz::from_json(nlohmann::json::parse(read_text(file)));
  const fs::path out = a.count("out") ? fs::path(a["out"]) : fs::path(file).parent_path() / "reshrunk";
  const std::uint64_t cycles = a.count("cycles") ? std::stoull(a["cycles"]) : 5000;
  const outcome r = p.evaluate(out / "work", source_of(d, "shrunk"), cycles, d.seed, steps{});
  print_outcome(r);
  if (!r.failed()) return 0;
  const auto sr = shrink(p, out / "work", d, r, cycles, d.seed, 3600, 1000);
  const outcome final_outcome = p.evaluate(out / "work", source_of(sr.design, "reproducer"), cycles, d.seed, steps{});
  write_reproducer(out, t, d, sr.design, r, final_outcome, out / "work");
  fmt::print("reproducer in {}\n", out.string());
  return 0;
}

// The generator's consistency without a compiler: determinism, re-typing, the JSON form,
// the avoided features, and shrinking steps that stay well-typed.
int cmd_selftest(std::map<std::string, std::string>& a) {
  const int count = a.count("count") ? std::stoi(a["count"]) : 200;
  int problems = 0;
  auto fail = [&](std::uint64_t seed, const std::string& what) {
    fmt::print("seed {}: {}\n", seed, what);
    ++problems;
  };
  const auto& tags = genfuzz::feature_tags();
  for (int k = 1; k <= count; ++k) {
    const auto seed = static_cast<std::uint64_t>(k);
    genfuzz::options o;
    o.size = 1 + k % 4;
    // Every third block leaves out a few features, which must then be absent.
    if (k % 3 == 0)
      for (std::size_t t = 0; t < tags.size(); ++t)
        if ((seed * 7 + t * 13) % 5 == 0) o.avoid.insert(tags[t]);
    const auto d = genfuzz::generate(seed, o);
    const std::string text = source_of(d, "x");
    if (source_of(genfuzz::generate(seed, o), "x") != text) fail(seed, "generation is not deterministic");
    auto copy = d;
    if (!genfuzz::retype(copy)) fail(seed, "the generated block does not re-type");
    if (source_of(copy, "x") != text) fail(seed, "re-typing changed the block");
    if (source_of(genfuzz::from_json(genfuzz::to_json(d)), "x") != text) fail(seed, "the JSON form loses information");
    for (const auto& b : d.blocks) {
      for (const auto& obj : b.objects) {
        if (o.avoid.count("children") && obj.kind == genfuzz::ok::child) fail(seed, "a child while avoiding children");
        if (o.avoid.count("rams") && obj.kind == genfuzz::ok::ram) fail(seed, "a memory while avoiding rams");
        if (o.avoid.count("fixed") && obj.t.fixed) fail(seed, "a fixed-point object while avoiding fixed");
        if (o.avoid.count("wide") && obj.t.w > 64 && obj.kind != genfuzz::ok::local) fail(seed, "a wide port or register while avoiding wide");
        for (const char* n : {"eval", "name", "rootp", "traceConfig", "contextp"})
          if (o.avoid.count("model-member-names") && obj.hname == n) fail(seed, std::string("the name ") + n + " while avoiding it");
      }
    }
    // A sample of shrinking steps: each result is well-typed and no larger.
    const std::size_t size = genfuzz::size_of(d);
    for (std::size_t c = seed % 7; c < 400; c += 37) {
      auto cand = genfuzz::shrink_candidate(d, c, "");
      if (!cand) break;
      auto check = *cand;
      if (!genfuzz::retype(check)) fail(seed, fmt::format("shrinking step {} is not well-typed", c));
      if (genfuzz::size_of(*cand) > size) fail(seed, fmt::format("shrinking step {} grew the block", c));
      (void)source_of(*cand, "x");
    }
  }
  fmt::print("{} blocks checked, {} problem(s)\n", count, problems);
  return problems ? 1 : 0;
}

int usage() {
  std::cerr << "usage: genfuzz write --seed N --out FILE.cpp [--graph FILE.json] [--size S] [--depth D] [--avoid TAGS] [--entry NAME]\n"
               "       genfuzz run [--seeds A-B] [--count N] [--minutes M] [--out DIR] [--cycles N] [--size S] [--depth D]\n"
               "                   [--avoid TAGS] [--no-shrink] [--shrink-minutes M] [--max-shrinks-per-signature N] [--keep-work]\n"
               "       genfuzz replay FILE.cpp [--cycles N] [--stim-seed S] [--out DIR]\n"
               "       genfuzz shrink GRAPH.json [--out DIR] [--cycles N]\n"
               "       genfuzz selftest [--count N]\n"
               "       genfuzz features\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  std::map<std::string, std::string> a;
  std::vector<std::string> positional;
  for (int i = 2; i < argc; ++i) {
    std::string x = argv[i];
    if (x.rfind("--", 0) == 0) {
      const std::string key = x.substr(2);
      const bool flag = key == "no-shrink" || key == "keep-work";
      if (flag) a[key] = "1";
      else if (i + 1 < argc) a[key] = argv[++i];
      else return usage();
    } else {
      positional.push_back(x);
    }
  }
  toolchain t;
  t.self = fs::canonical("/proc/self/exe").string();
  try {
    if (cmd == "write") return cmd_write(a);
    if (cmd == "run") return cmd_run(t, a);
    if (cmd == "replay" && positional.size() == 1) return cmd_replay(t, a, positional[0]);
    if (cmd == "shrink" && positional.size() == 1) return cmd_shrink(t, a, positional[0]);
    if (cmd == "selftest") return cmd_selftest(a);
    if (cmd == "features") {
      for (const auto& f : genfuzz::feature_tags()) fmt::print("{}\n", f);
      return 0;
    }
  } catch (const std::exception& ex) {
    std::cerr << "genfuzz: " << ex.what() << "\n";
    return 2;
  }
  return usage();
}
