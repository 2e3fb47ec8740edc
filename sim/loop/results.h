// Result files: one scenario's JSON (written atomically when it ends) and the suite's
// results.json, results.csv and report.md built from them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/loop/scenario_runner.h"

namespace invd {

// Writes to path.tmp, then renames: a reader never sees half a file.
void writeFileAtomically(const std::string& path, const std::string& text);

nlohmann::json scenarioResult(const std::string& name, int seed, const ScenarioRun& run);
nlohmann::json errorResult(const std::string& name, int seed, const std::string& error);

struct SuiteReport {
  std::string suite, planner;
  std::string weights;  // empty: none
  std::vector<nlohmann::json> scenarios;  // scenarioResult / errorResult objects in suite order
};

// Writes results.json, results.csv and report.md into dir.
void writeSuiteOutputs(const SuiteReport& report, const std::string& dir);

}  // namespace invd
