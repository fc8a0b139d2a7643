// Records of the infrared job's frames and cycle counts, and their comparison.
#include "apps/ir/frame_record.hpp"

#include <fmt/format.h>

#include <map>
#include <stdexcept>

namespace tailor::ir {

namespace {
constexpr const char* counted[] = {"cycles", "build_cycles", "fill_cycles"};
}

std::string frame_hash(std::span<const std::uint16_t> frame) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const std::uint16_t v : frame) {
    for (const unsigned byte : {v & 0xffu, static_cast<unsigned>(v >> 8)}) {
      h ^= byte;
      h *= 0x100000001b3ull;
    }
  }
  return fmt::format("{:016x}", h);
}

nlohmann::json record_of(const nlohmann::json& report) {
  nlohmann::json scenes = nlohmann::json::object();
  for (const auto& sc : report.at("scenes")) {
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& f : sc.at("per_frame")) {
      nlohmann::json r = {{"frame", f.at("frame")}, {"frame_hash", f.at("frame_hash")}};
      for (const char* k : counted) r[k] = f.at(k);
      frames.push_back(r);
    }
    scenes[sc.at("name").get<std::string>()] = frames;
  }
  return {{"tool", "tailor-ir"}, {"setup", report.at("setup")}, {"scenes", scenes}};
}

std::string record_text(const nlohmann::json& record) {
  std::string s = fmt::format("{{\"tool\": {}, \"setup\": {}, \"scenes\": {{", record.at("tool").dump(), record.at("setup").dump());
  bool first_scene = true;
  for (const auto& [name, frames] : record.at("scenes").items()) {
    s += fmt::format("{}\n {}: [", first_scene ? "" : ",", nlohmann::json(name).dump());
    first_scene = false;
    for (std::size_t i = 0; i < frames.size(); ++i) s += fmt::format("{}\n  {}", i ? "," : "", frames[i].dump());
    s += "\n ]";
  }
  return s + "\n}}\n";
}

std::vector<std::string> compare_with_record(const nlohmann::json& recorded, const nlohmann::json& report) {
  const auto now = record_of(report);
  if (!recorded.contains("scenes") || !recorded.contains("setup")) throw std::runtime_error("not a tailor-ir record (no 'scenes' or 'setup')");
  if (recorded.at("setup") != now.at("setup")) {
    throw std::runtime_error(fmt::format("the record is of the {} setup, this run the {}", recorded.at("setup").get<std::string>(),
                                         now.at("setup").get<std::string>()));
  }
  std::vector<std::string> out;
  for (const auto& [name, frames] : now.at("scenes").items()) {
    if (!recorded.at("scenes").contains(name)) {
      out.push_back(fmt::format("scene {}: not in the record", name));
      continue;
    }
    std::map<int, nlohmann::json> was;
    for (const auto& f : recorded.at("scenes").at(name)) was[f.at("frame").get<int>()] = f;
    for (const auto& f : frames) {
      const int n = f.at("frame").get<int>();
      const auto it = was.find(n);
      if (it == was.end()) {
        out.push_back(fmt::format("scene {} frame {}: not in the record", name, n));
        continue;
      }
      for (const auto& [key, value] : f.items()) {
        if (key == "frame") continue;
        // A run without a timed view has no cycle counts to compare.
        if (value.is_null()) continue;
        const auto& old = it->second.value(key, nlohmann::json());
        if (old != value) out.push_back(fmt::format("scene {} frame {}: {} {}, recorded {}", name, n, key, value.dump(), old.dump()));
      }
    }
  }
  return out;
}

}  // namespace tailor::ir
