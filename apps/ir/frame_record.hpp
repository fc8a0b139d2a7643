// A record of what the infrared job produced (each frame's hash and cycle counts), written
// once and compared on later runs, so that a change meant to keep behaviour (a rename, a
// refactor) is shown to keep it.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tailor::ir {

// FNV-1a over the frame's 16-bit values, low byte first, as 16 hex digits.
std::string frame_hash(std::span<const std::uint16_t> frame);

// The record of a report (tailor-ir's report.json): per scene and frame, the hash and, when a
// timed view ran, the cycle counts.
nlohmann::json record_of(const nlohmann::json& report);
// A record as text: one line a frame, so that a change to the record reads as a diff.
std::string record_text(const nlohmann::json& record);

// Every difference between a record and the one of a new report, one line each ("scene
// flyby frame 3: cycles 5724, recorded 5725"); empty when they agree. A frame or scene in
// one and not the other is a difference; a setup other than the record's is an error.
std::vector<std::string> compare_with_record(const nlohmann::json& recorded, const nlohmann::json& report);

}  // namespace tailor::ir
