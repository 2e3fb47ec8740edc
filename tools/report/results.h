// Result files: one scenario's JSON (written atomically when it ends) and the suite's
// results.json, results.csv and report.md built from them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/metrics/compare.h"
#include "sim/metrics/suite_metrics.h"
#include "sim/world/atomic_file.h"

namespace invd {

// A run that left no result of its own (timeout, crash): every figure unknown but the scores.
nlohmann::json errorResult(const std::string& name, int seed, const std::string& kind,
                           const std::string& error);
// A run a stop signal kept from finishing: status "interrupted", no figures. Suite outputs count
// it as not run and list it; --resume runs it.
nlohmann::json interruptedResult(const std::string& name, int seed, int signal);
bool isInterrupted(const nlohmann::json& result);

// The scenarios of a suite as the aggregate reads them; a failed run without figures gets
// failedRunMetrics().
std::vector<SuiteEntry> suiteEntries(const std::vector<nlohmann::json>& scenarios);
// Every scenario of a results.json for compareRuns, failed runs included (scored 0).
std::vector<RunEntry> compareEntries(const nlohmann::json& results);
// A JSON file (results.json, a done marker, open_loop.json). Throws std::runtime_error naming
// the file when it is missing or not JSON.
nlohmann::json readJsonFile(const std::string& path);
// invdrive run's exit code once the suite finished: 0 when every run is ok, 128 + signal when a
// stop signal interrupted runs, else 1.
int suiteExitCode(const std::vector<nlohmann::json>& scenarios);

struct SuiteReport {
  std::string suite, planner;
  std::string weights;  // empty: none
  std::vector<nlohmann::json>
      scenarios;  // scenarioResult (run_result.h) / errorResult / interruptedResult, in order
};

// Writes results.json, results.csv and report.md into dir.
void writeSuiteOutputs(const SuiteReport& report, const std::string& dir);

}  // namespace invd
