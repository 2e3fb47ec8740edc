// Where a scenario result came from: planner, weights, loop config, scenario file, network and
// invdrive version, so that --resume reuses only results made by the same run, and compare can
// warn when two sides ran different code or scenario files.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace invd {

// The SHA-256 of a file's bytes as 64 hex digits; throws std::runtime_error naming an unreadable
// file.
std::string sha256File(const std::string& path);
std::string sha256(const std::string& bytes);

// The version fixed at build time: `git describe --always --dirty`, or "unknown".
const char* invdriveVersion();

// Suite-level provenance: planner, the weights' and loop config's SHA-256 (null when none) and
// the version.
nlohmann::json runProvenance(const std::string& planner, const std::string& weights,
                             const std::string& loop_config);
// A job's provenance: runProvenance plus the scenario file's and its network's SHA-256.
nlohmann::json jobProvenance(const nlohmann::json& run, const std::string& scenario_file,
                             const std::string& network_file);

// Empty when `stored` equals `expected`; otherwise the first key that differs, as
// "weights_sha256 differs" or "no provenance".
std::string provenanceMismatch(const nlohmann::json& stored, const nlohmann::json& expected);

// Two results.json files: one line per difference in code version, and per scenario run by both
// whose scenario file or network differ. Empty when both carry the same (or no) provenance.
std::vector<std::string> provenanceWarnings(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace invd
