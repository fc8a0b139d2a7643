// The generator command line: lists blocks, emits Verilog of a block with its parameters,
// and regenerates (or checks) the shipped Verilog in rtl/.
#include "gen/main.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "hls/metrics.hpp"
#include "hls/registry.hpp"
#include "hls/rtl_adapter.hpp"
#include "hls/verilog.hpp"
#include "hls/verilog_naming.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A file whose text is unchanged is left alone, so its time stamp does not make the build
// Verilate and compile the models again.
void write_file(const fs::path& p, const std::string& text) {
  if (fs::exists(p) && read_file(p) == text) return;
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + p.string());
  out << text;
}

// The files that `regen` writes: file name -> (text, origin).
std::map<std::string, std::pair<std::string, std::string>> shipped_files(const hls::registry& r,
                                                                        const tailor::gen::program& self) {
  std::map<std::string, std::pair<std::string, std::string>> files;
  hls::net::emit_options options;
  options.generator = self.name;
  options.command = self.name + " regen";
  for (const auto& e : r.entries()) {
    for (const auto& values : e.shipped) {
      const auto design = r.build(e, values);
      const std::string origin = fmt::format("{} {}", e.name, hls::registry::describe(values));
      for (auto& f : hls::net::emit_verilog(design, options)) {
        auto it = files.find(f.file_name);
        if (it != files.end() && it->second.first != f.text) {
          throw std::runtime_error(fmt::format("module {} is emitted differently by '{}' and '{}'", f.module_name,
                                               it->second.second, origin));
        }
        if (it == files.end()) {
          for (const auto& w : f.warnings) fmt::print(stderr, "warning: {} ({}): {}\n", f.file_name, origin, w);
          files[f.file_name] = {f.text, origin};
        }
      }
    }
  }
  return files;
}

std::string manifest_text(const std::map<std::string, std::pair<std::string, std::string>>& files,
                          const tailor::gen::program& self) {
  std::string s = fmt::format("# Emitted Verilog in this folder, written by `{} regen` (do not edit).\n"
                              "# file  block and parameters that emit it\n",
                              self.name);
  for (const auto& [name, f] : files) s += fmt::format("{}  {}\n", name, f.second);
  return s;
}

std::vector<std::string> manifest_files(const fs::path& dir) {
  std::vector<std::string> out;
  std::istringstream in(read_file(dir / "MANIFEST"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    out.push_back(line.substr(0, line.find(' ')));
  }
  return out;
}

// The naming report over the shipped Verilog: per module, registers and wires named from the
// source against all, and whether the module meets the goal.
int naming_report(const fs::path& dir, const std::string& json_file, bool require_goal) {
  std::vector<hls::net::naming_figures> all;
  for (const auto& file : manifest_files(dir)) {
    for (auto& f : hls::net::count_names(read_file(dir / file))) all.push_back(std::move(f));
  }
  if (all.empty()) throw std::runtime_error("no modules in " + (dir / "MANIFEST").string());
  fmt::print("{:<28} {:>17} {:>17}  goal\n", "module", "named registers", "named wires");
  int missed = 0;
  std::string json = "{\n  \"modules\": [\n";
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& f = all[i];
    const bool ok = f.meets_goal();
    missed += ok ? 0 : 1;
    fmt::print("{:<28} {:>8} of {:<6} {:>8} of {:<6}  {}\n", f.module, f.named_registers, f.registers, f.named_wires,
               f.wires, ok ? "met" : "MISSED");
    std::vector<std::string> quoted;
    for (const auto& a : f.anonymous) quoted.push_back("\"" + a + "\"");
    json += fmt::format("    {{\"module\": \"{}\", \"registers\": {}, \"named_registers\": {}, \"wires\": {}, "
                        "\"named_wires\": {}, \"meets_goal\": {}, \"anonymous\": [{}]}}{}\n",
                        f.module, f.registers, f.named_registers, f.wires, f.named_wires, ok ? "true" : "false",
                        fmt::join(quoted, ", "), i + 1 < all.size() ? "," : "");
  }
  json += "  ]\n}\n";
  fmt::print("{} of {} modules meet the goal (every register named, at least half of the wires)\n",
             all.size() - static_cast<std::size_t>(missed), all.size());
  if (!json_file.empty()) write_file(json_file, json);
  if (missed && require_goal) {
    for (const auto& f : all) {
      if (f.meets_goal()) continue;
      std::vector<std::string> shown(f.anonymous.begin(), f.anonymous.begin() + std::min<std::size_t>(8, f.anonymous.size()));
      fmt::print(stderr, "{}: anonymous: {}{}\n", f.module, fmt::join(shown, ", "), f.anonymous.size() > 8 ? ", ..." : "");
    }
    return 1;
  }
  return 0;
}

}  // namespace

namespace tailor::gen {

int main(int argc, char** argv, const hls::registry& reg, const program& self) {
  CLI::App app{self.name + ": " + self.about, self.name};
  app.require_subcommand(1);

  auto* list = app.add_subcommand("list", "list the blocks, their parameters and shipped configurations");

  std::string block;
  std::vector<std::string> params;
  std::string out_dir = ".", single_file, adapter_file, model_class, fault;
  auto* emit = app.add_subcommand("emit", "emit the Verilog of a block");
  emit->add_option("block", block, "block name (see `" + self.name + " list`)")->required();
  emit->add_option("-p,--param", params, "parameter as name=value (repeatable)");
  emit->add_option("-o,--out-dir", out_dir, "folder for one file per module (default: .)");
  emit->add_option("--single-file", single_file, "write all modules into this one file instead");
  emit->add_option("--adapter", adapter_file, "also write the C++ port adapter for the Verilated model");
  emit->add_option("--model-class", model_class, "class name of the Verilated model (with --adapter)");
  emit->add_option("--inject-fault", fault, "test only: print the n-th operator FROM as TO (every one with all), as FROM:TO[:n|:all]");

  auto* netlist = app.add_subcommand("netlist", "print the traced netlist of a block as text");
  netlist->add_option("block", block)->required();
  netlist->add_option("-p,--param", params);

  auto* metrics = app.add_subcommand("metrics", "print node counts, state bits and the longest path of a block");
  metrics->add_option("block", block)->required();
  metrics->add_option("-p,--param", params);

  std::string rtl_dir = "rtl";
  auto* regen = app.add_subcommand("regen", "regenerate the shipped Verilog in rtl/");
  regen->add_option("--rtl-dir", rtl_dir, "folder of the shipped Verilog (default: rtl)");
  auto* check = app.add_subcommand("check", "exit 1 if rtl/ differs from what regen would write");
  check->add_option("--rtl-dir", rtl_dir, "folder of the shipped Verilog (default: rtl)");

  bool require_goal = false;
  std::string names_json;
  auto* names = app.add_subcommand("names", "count named and anonymous registers and wires in each module of rtl/");
  names->add_option("--rtl-dir", rtl_dir, "folder of the shipped Verilog (default: rtl)");
  names->add_option("--json", names_json, "also write the figures as JSON to this file");
  names->add_flag("--require-goal", require_goal,
                  "exit 1 unless every module names every register and at least half of its wires");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*list) {
      for (const auto& e : reg.entries()) {
        fmt::print("{}\n  {}\n", e.name, e.help);
        for (const auto& p : e.params) {
          if (p.choices.empty()) {
            fmt::print("  -p {}=<{}..{}>  {} (default {})\n", p.name, p.min_value, p.max_value, p.help, p.default_value);
          } else {
            fmt::print("  -p {}=<{}>  {} (default {})\n", p.name, fmt::join(p.choices, "|"), p.help, p.default_value);
          }
        }
        for (const auto& s : e.shipped) fmt::print("  shipped: {}\n", s.empty() ? "(no parameters)" : hls::registry::describe(s));
      }
      return 0;
    }
    if (*emit || *netlist || *metrics) {
      const auto& e = reg.find(block);
      const auto values = reg.resolve(e, params);
      const auto design = reg.build(e, values);
      if (*netlist) {
        fmt::print("{}", hls::net::to_text(design));
        return 0;
      }
      if (*metrics) {
        fmt::print("{}", hls::net::to_text(hls::net::measure(design)));
        return 0;
      }
      hls::net::emit_options options;
      options.generator = self.name;
      options.command = fmt::format("{} emit {}{}", self.name, block, values.empty() ? "" : " -p ");
      for (auto it = values.begin(); it != values.end(); ++it)
        options.command += fmt::format("{}{}={}", it == values.begin() ? "" : " -p ", it->first, it->second);
      if (!fault.empty()) options.fault = hls::net::parse_injected_fault(fault);
      const auto files = hls::net::emit_verilog(design, options);
      for (const auto& f : files)
        for (const auto& w : f.warnings) fmt::print(stderr, "warning: {}\n", w);
      if (!single_file.empty()) {
        std::string all;
        for (const auto& f : files) all += f.text + "\n";
        write_file(single_file, all);
        fmt::print("{}\n", single_file);
      } else {
        for (const auto& f : files) {
          write_file(fs::path(out_dir) / f.file_name, f.text);
          fmt::print("{}\n", (fs::path(out_dir) / f.file_name).string());
        }
      }
      if (!adapter_file.empty()) {
        if (model_class.empty()) throw std::invalid_argument("--adapter needs --model-class");
        write_file(adapter_file, hls::net::emit_rtl_adapter(design, model_class, model_class + "_adapter", self.name));
      }
      return 0;
    }
    if (*names) return naming_report(fs::path(rtl_dir), names_json, require_goal);
    if (*regen || *check) {
      const auto files = shipped_files(reg, self);
      const fs::path dir(rtl_dir);
      if (*regen) {
        if (fs::exists(dir / "MANIFEST")) {
          for (const auto& old : manifest_files(dir)) {
            if (!files.count(old) && fs::exists(dir / old)) {
              fs::remove(dir / old);
              fmt::print("removed {}\n", (dir / old).string());
            }
          }
        }
        for (const auto& [name, f] : files) {
          const fs::path p = dir / name;
          if (!fs::exists(p) || read_file(p) != f.first) {
            write_file(p, f.first);
            fmt::print("wrote {}  ({})\n", p.string(), f.second);
          }
        }
        write_file(dir / "MANIFEST", manifest_text(files, self));
        fmt::print("{} files in {} are up to date\n", files.size(), dir.string());
        return 0;
      }
      int stale = 0;
      for (const auto& [name, f] : files) {
        const fs::path p = dir / name;
        if (!fs::exists(p)) {
          fmt::print(stderr, "missing: {} ({})\n", p.string(), f.second);
          ++stale;
        } else if (read_file(p) != f.first) {
          fmt::print(stderr, "stale: {} differs from what {} emits\n", p.string(), f.second);
          ++stale;
        }
      }
      if (!fs::exists(dir / "MANIFEST") || read_file(dir / "MANIFEST") != manifest_text(files, self)) {
        fmt::print(stderr, "stale: {}\n", (dir / "MANIFEST").string());
        ++stale;
      }
      if (stale) {
        fmt::print(stderr, "{} file(s) in {} are stale: run `{} regen --rtl-dir {}`\n", stale, dir.string(), self.name,
                   dir.string());
        return 1;
      }
      fmt::print("{} files in {} match the generator\n", files.size(), dir.string());
      return 0;
    }
  } catch (const std::exception& ex) {
    fmt::print(stderr, "{}: {}\n", self.name, ex.what());
    return 2;
  }
  return 0;
}

}  // namespace tailor::gen
