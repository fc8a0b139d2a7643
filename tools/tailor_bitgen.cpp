// tailor-bitgen: the FPGA flow. Yosys, nextpnr-ice40 and icepack turn the emitted board core
// (rtl/) and the iCEBreaker glue into a bitstream; Yosys synth_ecp5 and synth_xilinx give the
// resources of every shipped everything-in-hardware rasteriser. Writes report.json and
// summary.txt (docs/bitgen.md).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "board/link_protocol.hpp"
#include "board/video_mode.hpp"
#include "tools/board_benchmark.hpp"
#include "tools/timing_signoff.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

struct options {
  std::string source_dir = TAILOR_SOURCE_DIR;
  std::string out_dir = "out/bitgen";
  bool large_fpgas = true;
  int seed = 1;   // the first placement seed: the bitstream's
  int seeds = 3;  // seeds placed and routed, from `seed` on: fmax min, median, max
  int benchmark_frames = -1;  // all of the fly-by
};

// The board build: the shipped core and its children, the glue, the pins, the clock goal.
struct board_build {
  std::string name = "icebreaker";
  std::string device = "iCE40UP5K-SG48";
  std::string top = "icebreaker_top";
  // The shipped core: rtl/MANIFEST lists its file and its children's under this entry.
  std::string manifest_entry = fmt::format("display_board cycles_per_bit={}", tailor::board::link_command::shipped_cycles_per_bit);
  std::string glue = "bitgen/icebreaker/icebreaker_top.v";
  std::string pcf = "constraints/icebreaker.pcf";
  // One clock carries the video (25.175 MHz goal) and the raster logic (30 MHz goal): it
  // must close at the higher.
  double video_goal_mhz = tailor::board::video_mode::pixel_mhz;
  double raster_goal_mhz = 30.0;
  double clock_goal_mhz = std::max(video_goal_mhz, raster_goal_mhz);
  std::set<std::string> clocks = {"clk"};  // the nets that clock the design (icebreaker_top.v)
};

// The files of rtl/ that `tailor-gen regen` wrote for one shipped block (rtl/MANIFEST).
std::vector<fs::path> manifest_files(const fs::path& rtl, const std::string& entry) {
  std::ifstream in(rtl / "MANIFEST");
  if (!in) throw std::runtime_error("tailor-bitgen: cannot read " + (rtl / "MANIFEST").string() + " (run tailor-gen regen)");
  std::vector<fs::path> files;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto gap = line.find("  ");
    if (gap == std::string::npos) continue;
    auto rest = line.substr(gap + 2);
    while (!rest.empty() && rest.back() == ' ') rest.pop_back();
    if (rest == entry) files.push_back(rtl / line.substr(0, gap));
  }
  if (files.empty()) throw std::runtime_error("tailor-bitgen: rtl/MANIFEST lists no files for '" + entry + "'");
  return files;
}

// Shipped rasterisers with every stage in hardware, by top module in rtl/.
struct large_config {
  std::string name, top;
};
const std::vector<large_config> large_configs = {{"raster_ir", "raster_ir_parallel_setup"},
                                                 {"raster_ir_serial", "raster_ir_serial_setup"},
                                                 {"colour_raster_gv", "colour_raster_gv"}};

// A part's resources (its data sheet) and what a synthesis's cells take of them.
struct part {
  std::string name;
  long long luts, ffs, brams, multipliers;
};
const std::vector<part> ecp5_parts = {{"LFE5U-12F", 12000, 12000, 32, 28}, {"LFE5U-25F", 24000, 24000, 56, 28},
                                      {"LFE5U-45F", 44000, 44000, 108, 72}, {"LFE5U-85F", 84000, 84000, 208, 156}};
const std::vector<part> xc7_parts = {{"XC7A35T", 20800, 41600, 50, 90}, {"XC7A50T", 32600, 65200, 75, 120},
                                     {"XC7A100T", 63400, 126800, 135, 240}, {"XC7A200T", 134600, 269200, 365, 740}};

// LUTs (carry cells and LUT RAM counted as the LUTs they take), flip-flops, block RAMs
// (36 Kb on 7-series, an 18 Kb half counting as a half) and multipliers of a cell count.
json resources_of(const json& cells, const std::string& family) {
  auto n = [&](const char* c) { return cells.contains(c) ? cells.at(c).get<long long>() : 0LL; };
  json r;
  if (family == "ecp5") {
    r["luts"] = n("LUT4") + 2 * n("CCU2C") + 4 * n("TRELLIS_DPR16X4");
    r["ffs"] = n("TRELLIS_FF");
    r["brams"] = n("DP16KD") + n("PDPW16KD");
    r["multipliers"] = n("MULT18X18D");
  } else {
    r["luts"] = n("LUT1") + n("LUT2") + n("LUT3") + n("LUT4") + n("LUT5") + n("LUT6") + 4 * n("RAM32M") + 4 * n("RAM64M") +
                2 * n("RAM32X1D") + 2 * n("RAM64X1D") + 4 * n("RAM128X1D") + n("SRL16E") + n("SRLC32E");
    r["ffs"] = n("FDRE") + n("FDSE") + n("FDCE") + n("FDPE");
    r["brams"] = n("RAMB36E1") + (n("RAMB18E1") + 1) / 2;
    r["multipliers"] = n("DSP48E1");
  }
  return r;
}

// The smallest part of the family that holds the resources, or "none of" the family's parts.
std::string smallest_part(const json& r, const std::string& family) {
  for (const auto& p : family == "ecp5" ? ecp5_parts : xc7_parts) {
    if (r["luts"].get<long long>() <= p.luts && r["ffs"].get<long long>() <= p.ffs && r["brams"].get<long long>() <= p.brams &&
        r["multipliers"].get<long long>() <= p.multipliers) {
      return p.name;
    }
  }
  return "none of " + std::string(family == "ecp5" ? "LFE5U-12F..85F" : "XC7A35T..200T");
}

class step_timer {
 public:
  step_timer(int index, int total, std::string what) : what_(std::move(what)), start_(clock::now()) {
    std::cerr << fmt::format("[{}/{}] {} ...", index, total, what_) << std::flush;
  }
  double done() {
    const double s = std::chrono::duration<double>(clock::now() - start_).count();
    std::cerr << fmt::format(" {:.1f} s\n", s);
    return s;
  }

 private:
  using clock = std::chrono::steady_clock;
  std::string what_;
  clock::time_point start_;
};

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

// Runs a command with its output in `log`; a failure names the log.
void run(const std::string& command, const fs::path& log, bool allow_failure = false, int* status = nullptr) {
  const int rc = std::system((command + " > " + quote(log) + " 2>&1").c_str());
  const int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : 1;
  if (status) *status = code;
  if (code != 0 && !allow_failure) {
    throw std::runtime_error(fmt::format("tailor-bitgen: command failed (exit {}), see {}:\n  {}", code, log.string(), command));
  }
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("tailor-bitgen: cannot read " + p.string());
  return json::parse(in);
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) throw std::runtime_error("tailor-bitgen: cannot write " + p.string());
}

// Yosys script for a synthesis, with the statistics as JSON.
fs::path yosys_script(const fs::path& dir, const std::string& name, const std::vector<fs::path>& files,
                      const std::string& synth, const fs::path& stat_json) {
  std::ostringstream s;
  for (const auto& f : files) s << "read_verilog " << f.string() << "\n";
  s << synth << "\n";
  s << "tee -q -o " << stat_json.string() << " stat -json\n";
  const auto script = dir / (name + ".ys");
  write_text(script, s.str());
  return script;
}

// The "modules" object of a `stat -json` file. Yosys 0.23 appends its text hierarchy inside
// the JSON when modules nest below several tops, so only that object is parsed.
json read_stat_modules(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("tailor-bitgen: cannot read " + p.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto key = text.find("\"modules\"");
  const auto open = key == std::string::npos ? key : text.find('{', key);
  if (open == std::string::npos) throw std::runtime_error("tailor-bitgen: no modules in " + p.string());
  int depth = 0;
  for (std::size_t i = open; i < text.size(); ++i) {
    if (text[i] == '{') ++depth;
    else if (text[i] == '}' && --depth == 0) return json::parse(text.substr(open, i - open + 1));
  }
  throw std::runtime_error("tailor-bitgen: unterminated statistics in " + p.string());
}

// Cells of a module and everything below it, by type: a cell whose type is a module counts
// as that module's cells (Yosys's stat lists each module once, its instances as cells).
json hierarchy_cells(const json& modules, const std::string& top) {
  auto key = [&](const std::string& name) -> std::string {
    if (modules.contains(name)) return name;
    if (modules.contains("\\" + name)) return "\\" + name;
    return "";
  };
  std::map<std::string, long long> total;
  std::function<void(const std::string&, long long)> add = [&](const std::string& name, long long times) {
    const auto k = key(name);
    if (k.empty()) throw std::runtime_error("tailor-bitgen: module " + name + " missing from the statistics");
    for (const auto& [type, n] : modules.at(k).at("num_cells_by_type").items()) {
      const std::string t = !type.empty() && type[0] == '\\' ? type.substr(1) : type;
      if (!key(t).empty()) add(t, times * n.get<long long>());
      else total[t] += times * n.get<long long>();
    }
  };
  add(top, 1);
  json j = json::object();
  for (const auto& [t, n] : total) j[t] = n;
  return j;
}

json used_of(const json& utilization, const std::string& kind) {
  const auto& u = utilization.at(kind);
  return {{"used", u.at("used")}, {"available", u.at("available")}};
}

// The stages of one flow run share these.
struct flow {
  const options& o;
  fs::path src, out;
  board_build board;
  int steps = 0, step = 0;
  json report;
};

// ---- the board: synthesis, then place and route over several seeds, then the bitstream ----

fs::path synthesise_board(flow& f) {
  std::vector<fs::path> files = manifest_files(f.src / "rtl", f.board.manifest_entry);
  files.push_back(f.src / f.board.glue);
  for (const auto& file : files) {
    if (!fs::exists(file)) throw std::runtime_error("tailor-bitgen: missing " + file.string() + " (run tailor-gen regen)");
  }
  const auto netlist = f.out / (f.board.name + ".json");
  const auto stat_json = f.out / (f.board.name + "_yosys_stat.json");
  step_timer t(++f.step, f.steps, "yosys synth_ice40 -dsp -spram (" + f.board.top + ")");
  const auto script = yosys_script(f.out, f.board.name + "_synth", files,
                                   "synth_ice40 -dsp -spram -top " + f.board.top + " -json " + netlist.string(), stat_json);
  run("yosys -q -s " + quote(script), f.out / (f.board.name + "_yosys.log"));
  f.report["seconds"]["yosys"] = t.done();
  f.report["yosys_cells"] = read_json(stat_json).at("design").at("num_cells_by_type");
  return netlist;
}

// One placement seed: nextpnr's routed fmax and icetime's, after the sign-off checks.
struct seed_run {
  int seed = 0;
  fs::path asc;
  json pnr;  // nextpnr's report
  double nextpnr_mhz = 0, icetime_mhz = 0;
  double signoff_mhz() const { return std::min(nextpnr_mhz, icetime_mhz); }
};

seed_run place_and_route(flow& f, const fs::path& netlist, int seed) {
  const std::string stem = fmt::format("{}_seed{}", f.board.name, seed);
  seed_run r;
  r.seed = seed;
  r.asc = f.out / (stem + ".asc");
  const auto pnr_report = f.out / (stem + "_nextpnr_report.json");
  const auto routed = f.out / (stem + "_routed.json");
  const auto log = f.out / (stem + "_nextpnr.log");
  for (const auto& stale : {pnr_report, routed, r.asc}) fs::remove(stale);  // an earlier run's must not stand in
  step_timer t(++f.step, f.steps,
               fmt::format("nextpnr-ice40 --up5k --package sg48 --freq {} --seed {}, icetime", f.board.clock_goal_mhz, seed));
  int status = 0;
  run(fmt::format("nextpnr-ice40 --up5k --package sg48 --json {} --pcf {} --asc {} --freq {} --seed {} --report {} --write {}",
                  quote(netlist), quote(f.src / f.board.pcf), quote(r.asc), f.board.clock_goal_mhz, seed, quote(pnr_report),
                  quote(routed)),
      log, true, &status);
  if (!fs::exists(pnr_report) || !fs::exists(routed)) throw std::runtime_error("tailor-bitgen: nextpnr failed, see " + log.string());
  r.pnr = read_json(pnr_report);
  // The sign-off: a hard cell off the clock, or a clock domain the design does not have,
  // would leave paths out of the figure.
  const auto failures = tailor::bitgen::signoff_failures(read_json(routed), r.pnr, f.board.clocks);
  if (!failures.empty()) throw std::runtime_error("tailor-bitgen: seed " + std::to_string(seed) + ": " + failures);
  fs::remove(routed);  // 10 MB, and checked
  for (const auto& [name, figures] : r.pnr.at("fmax").items()) r.nextpnr_mhz = figures.at("achieved").get<double>();
  r.icetime_mhz = tailor::bitgen::run_icetime(r.asc, f.src / f.board.pcf, f.out, f.board.clock_goal_mhz).fmax_mhz;
  f.report["seconds"][fmt::format("nextpnr_seed{}", seed)] = t.done();
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// Runs every seed; the first seed's routed design is the bitstream. Returns its sign-off fmax.
double build_board(flow& f) {
  const auto netlist = synthesise_board(f);
  std::vector<seed_run> runs;
  for (int k = 0; k < f.o.seeds; ++k) runs.push_back(place_and_route(f, netlist, f.o.seed + k));
  const seed_run& built = runs.front();
  const auto bin = f.out / (f.board.name + ".bin");
  {
    step_timer t(++f.step, f.steps, "icepack");
    fs::remove(bin);
    run("icepack " + quote(built.asc) + " " + quote(bin), f.out / (f.board.name + "_icepack.log"));
    f.report["seconds"]["icepack"] = t.done();
  }
  const auto& util = built.pnr.at("utilization");
  f.report["utilization"] = {{"logic_cells", used_of(util, "ICESTORM_LC")},
                             {"dsp", used_of(util, "ICESTORM_DSP")},
                             {"block_ram", used_of(util, "ICESTORM_RAM")},
                             {"spram", used_of(util, "ICESTORM_SPRAM")},
                             {"pll", used_of(util, "ICESTORM_PLL")},
                             {"io", used_of(util, "SB_IO")}};
  std::vector<double> signoff, nextpnr, icetime;
  json seeds = json::array();
  for (const auto& r : runs) {
    signoff.push_back(r.signoff_mhz());
    nextpnr.push_back(r.nextpnr_mhz);
    icetime.push_back(r.icetime_mhz);
    seeds.push_back({{"seed", r.seed}, {"nextpnr_fmax_mhz", r.nextpnr_mhz}, {"icetime_fmax_mhz", r.icetime_mhz},
                     {"signoff_fmax_mhz", r.signoff_mhz()}});
  }
  auto spread = [](const std::vector<double>& v) {
    return json{{"min", *std::min_element(v.begin(), v.end())}, {"median", median(v)}, {"max", *std::max_element(v.begin(), v.end())}};
  };
  const double goal = f.board.clock_goal_mhz;
  const bool met = built.signoff_mhz() >= goal;
  f.report["clocks"] = json::array({{{"clock", *f.board.clocks.begin()},
                                     {"role", "the board's only clock: pixel clock and raster clock (the serial fill, the sensor stage)"},
                                     {"goal_mhz", goal},
                                     {"video_goal_mhz", f.board.video_goal_mhz},
                                     {"raster_goal_mhz", f.board.raster_goal_mhz},
                                     {"runs_at_mhz", tailor::board::link_command::board_clock_hz / 1e6},
                                     {"fmax_mhz", built.signoff_mhz()},
                                     {"nextpnr_fmax_mhz", built.nextpnr_mhz},
                                     {"icetime_fmax_mhz", built.icetime_mhz},
                                     {"met", met}}});
  f.report["timing"] = {
      {"bitstream_seed", built.seed},
      {"seeds", seeds},
      {"signoff_fmax_mhz", spread(signoff)},
      {"nextpnr_fmax_mhz", spread(nextpnr)},
      {"icetime_fmax_mhz", spread(icetime)},
      {"checks",
       "every DSP, SPRAM and block RAM is clocked by a design clock, and nextpnr reports no other clock domain (the flow "
       "fails otherwise, naming the cell); no multi-cycle path is assumed"},
      {"signoff", "the lower of nextpnr's routed fmax and icetime's (Lattice's cell delays, the DSPs' included) on the same routed design"}};
  f.report["timing_met"] = met;
  f.report["bitstream"] = bin.string();
  f.report["bitstream_bytes"] = fs::exists(bin) ? static_cast<long long>(fs::file_size(bin)) : 0;
  return built.signoff_mhz();
}

void benchmark_board(flow& f, double fmax) {
  tailor::bitgen::board_benchmark bench;
  {
    step_timer t(++f.step, f.steps, "infrared benchmark: the serial fill's cycle model on the fly-by, frame");
    bench = tailor::bitgen::run_board_benchmark(f.o.benchmark_frames);
    f.report["seconds"]["benchmark"] = t.done();
  }
  f.report.update(tailor::bitgen::board_benchmark_report(bench, fmax));
}

// ---- larger FPGAs: the shipped everything-in-hardware rasterisers ----
// One hierarchical synthesis per family covers every configuration: a wrapper instantiates
// each top, every module is synthesised once (the configurations share all but their setup
// unit), and each configuration's totals are composed from its hierarchy.
void synthesise_large_fpgas(flow& f) {
  std::vector<fs::path> rtl_files;
  for (const auto& e : fs::directory_iterator(f.src / "rtl")) {
    if (e.path().extension() == ".v") rtl_files.push_back(e.path());
  }
  std::sort(rtl_files.begin(), rtl_files.end());
  std::string wrapper = "// Instantiates every shipped configuration for one hierarchical synthesis.\nmodule tailor_all_configs;\n";
  // (* keep *): the instances have no connections, and must not be optimised away.
  for (const auto& c : large_configs) wrapper += fmt::format("  (* keep *) {} {} ();\n", c.top, c.name);
  wrapper += "endmodule\n";
  write_text(f.out / "tailor_all_configs.v", wrapper);
  rtl_files.push_back(f.out / "tailor_all_configs.v");
  for (const auto& [family, synth] : {std::pair<std::string, std::string>{"ecp5", "synth_ecp5 -noflatten"},
                                      std::pair<std::string, std::string>{"xilinx", "synth_xilinx -family xc7"}}) {
    step_timer t(++f.step, f.steps, fmt::format("yosys {} (every shipped rasteriser)", synth));
    const auto stat = f.out / fmt::format("large_{}_stat.json", family);
    const auto script = yosys_script(f.out, "large_" + family, rtl_files, synth + " -top tailor_all_configs", stat);
    run("yosys -q -s " + quote(script), f.out / fmt::format("large_{}_yosys.log", family));
    const auto modules = read_stat_modules(stat);
    for (const auto& c : large_configs) {
      const auto cells = hierarchy_cells(modules, c.top);
      f.report["large_fpgas"][c.name][family] = cells;
      const auto r = resources_of(cells, family);
      f.report["large_fpgas"][c.name][family + "_resources"] = r;
      f.report["large_fpgas"][c.name][family + "_smallest_part"] = smallest_part(r, family);
    }
    f.report["seconds"]["large_" + family] = t.done();
  }
  f.report["large_fpgas"]["fmax"] =
      "none claimed: these are Yosys resource figures without place and route (no nextpnr for ECP5 or 7-series in this "
      "toolchain), and Yosys maps the rasterisers' multipliers to MULT18X18D and DSP48E1 without their registers, so a "
      "timing estimate would not cover the DSP paths";
}

std::string summary_text(const flow& f) {
  const auto& r = f.report;
  std::ostringstream s;
  s << fmt::format("tailor-bitgen: {} ({})\n", f.board.name, f.board.device);
  for (const auto& [k, v] : r["utilization"].items()) {
    s << fmt::format("  {:<12} {:>5} of {:>5}\n", k, v["used"].get<int>(), v["available"].get<int>());
  }
  for (const auto& c : r["clocks"]) {
    s << fmt::format("  clock {:<6} fmax {:.2f} MHz signed off (nextpnr {:.2f}, icetime {:.2f}; seed {}), goal {:.3f} MHz "
                     "(raster {:.0f}, video {:.3f}): {}; runs at {:.3f}\n",
                     c["clock"].get<std::string>(), c["fmax_mhz"].get<double>(), c["nextpnr_fmax_mhz"].get<double>(),
                     c["icetime_fmax_mhz"].get<double>(), r["timing"]["bitstream_seed"].get<int>(), c["goal_mhz"].get<double>(),
                     c["raster_goal_mhz"].get<double>(), c["video_goal_mhz"].get<double>(), c["met"].get<bool>() ? "met" : "MISSED",
                     c["runs_at_mhz"].get<double>());
  }
  const auto& spread = r["timing"]["signoff_fmax_mhz"];
  s << fmt::format("  timing       {} seeds: fmax min {:.2f}, median {:.2f}, max {:.2f} MHz; every DSP, SPRAM and block RAM on clk\n",
                   r["timing"]["seeds"].size(), spread["min"].get<double>(), spread["median"].get<double>(),
                   spread["max"].get<double>());
  s << fmt::format("  bitstream    {} ({} bytes)\n", r["bitstream"].get<std::string>(), r["bitstream_bytes"].get<long long>());
  s << "  partition    in the FPGA: link, serial fill, sensor stage, frame buffers, video; on the host: geometry, setup, "
       "span insertion\n";
  const auto& b = r["benchmark"];
  const auto& fill = b["fill_cycles_per_frame"];
  s << fmt::format("  benchmark    {} fly-by frames, each equal to the C-sim's: fill {:.0f} cycles a frame (min {:.0f}, max {:.0f}) "
                   "+ sensor stage {:.0f}\n",
                   b["frames"].get<int>(), fill["mean"].get<double>(), fill["min"].get<double>(), fill["max"].get<double>(),
                   b["sensor_cycles_per_frame"].get<double>());
  s << fmt::format("               {:.0f} frames/s at the board's 25.125 MHz (worst {:.0f}), {:.0f} at fmax (worst {:.0f})\n",
                   b["fps_at_board_clock"]["mean"].get<double>(), b["fps_at_board_clock"]["worst"].get<double>(),
                   b["fps_at_fmax"]["mean"].get<double>(), b["fps_at_fmax"]["worst"].get<double>());
  const auto& l = r["link"];
  s << fmt::format("  link         {:.0f} baud: {:.0f} bytes a frame filled on the board (max {:.0f}), {:.2f} frames/s; "
                   "{} bytes, {:.2f} frames/s as pixels\n",
                   l["baud"].get<double>(), l["bytes_per_frame_filled_on_the_board"]["mean"].get<double>(),
                   l["bytes_per_frame_filled_on_the_board"]["max"].get<double>(),
                   l["frames_per_second_filled_on_the_board"]["mean"].get<double>(), l["bytes_per_frame_uploaded_as_pixels"].get<long long>(),
                   l["frames_per_second_uploaded_as_pixels"].get<double>());
  s << fmt::format("  video        640x480 at {:.2f} Hz\n", r["video"]["refresh_hz"].get<double>());
  if (f.o.large_fpgas) {
    for (const auto& c : large_configs) {
      for (const auto& family : {"ecp5", "xilinx"}) {
        std::string line;
        for (const auto& [cell, n] : r["large_fpgas"][c.name][family].items()) {
          if (n.get<long long>() >= 1) line += fmt::format(" {} {}", cell, n.get<long long>());
        }
        const auto& res = r["large_fpgas"][c.name][std::string(family) + "_resources"];
        s << fmt::format("  {} on {}:{}\n      {} LUTs, {} flip-flops, {} block RAMs, {} multipliers: fits {} (by cell counts, before place and route)\n",
                         c.name, family, line, res["luts"].get<long long>(), res["ffs"].get<long long>(), res["brams"].get<long long>(),
                         res["multipliers"].get<long long>(), r["large_fpgas"][c.name][std::string(family) + "_smallest_part"].get<std::string>());
      }
    }
    s << "  large FPGAs  resources only; fmax " << r["large_fpgas"]["fmax"].get<std::string>() << "\n";
  }
  return s.str();
}

int run_flow(const options& o) {
  flow f{o, o.source_dir, o.out_dir};
  fs::create_directories(f.out);
  f.steps = 3 + o.seeds + (o.large_fpgas ? 2 : 0);
  f.report["tool"] = "tailor-bitgen";
  f.report["board"] = f.board.name;
  f.report["device"] = f.board.device;
  const double fmax = build_board(f);
  benchmark_board(f, fmax);
  if (o.large_fpgas) synthesise_large_fpgas(f);
  write_text(f.out / "report.json", f.report.dump(2) + "\n");
  const auto summary = summary_text(f);
  write_text(f.out / "summary.txt", summary);
  std::cout << summary << "report: " << (f.out / "report.json").string() << "\n";
  if (!f.report["timing_met"].get<bool>()) {
    std::cerr << fmt::format("tailor-bitgen: timing goal missed (see {})\n", (f.out / "summary.txt").string());
    return 1;
  }
  return 0;
}

// `tailor-bitgen check-routed`: the sign-off checks on a routed design of one's own.
int check_routed(const std::string& routed, const std::string& report, const std::vector<std::string>& clocks) {
  const auto failures = tailor::bitgen::signoff_failures(read_json(routed), read_json(report), {clocks.begin(), clocks.end()});
  if (failures.empty()) {
    std::cout << "sign-off checks pass: every DSP, SPRAM and block RAM is on a design clock, and no other clock domain\n";
    return 0;
  }
  std::cerr << failures;
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tailor-bitgen: Yosys, nextpnr-ice40 and icepack for the iCEBreaker build; resources on larger FPGAs"};
  options o;
  app.add_option("-o,--out", o.out_dir, "output folder (default: out/bitgen)");
  app.add_option("--source-dir", o.source_dir, "the project's source folder (rtl/, bitgen/, constraints/)");
  app.add_option("--seed", o.seed, "first nextpnr placement seed, the bitstream's (default: 1)");
  app.add_option("--seeds", o.seeds, "placement seeds to route, from --seed on (default: 3)")->check(CLI::PositiveNumber);
  bool no_large = false;
  app.add_flag("--no-large-fpgas", no_large, "skip synth_ecp5 and synth_xilinx of the shipped rasterisers");
  app.add_option("--benchmark-frames", o.benchmark_frames, "fly-by frames for the benchmark (default: all)")->check(CLI::PositiveNumber);
  std::string routed, pnr_report;
  std::vector<std::string> clocks = {"clk"};
  auto* check = app.add_subcommand("check-routed", "run the sign-off checks on a routed design (nextpnr --write and --report)");
  check->add_option("routed", routed, "nextpnr's routed design (--write)")->required();
  check->add_option("report", pnr_report, "nextpnr's report (--report)")->required();
  check->add_option("--clock", clocks, "a net that clocks the design (repeatable; default: clk)");
  CLI11_PARSE(app, argc, argv);
  o.large_fpgas = !no_large;
  try {
    if (*check) return check_routed(routed, pnr_report, clocks);
    return run_flow(o);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
