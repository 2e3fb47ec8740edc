// The suite aggregate of ScenarioMetrics, and the JSON/CSV forms of both (METRICS.md names).
// Timing figures live in a separate JSON object so result files compare byte for byte.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/metrics/scenario_metrics.h"

namespace invd {

struct MetricInfo {
  const char* name;
  bool lower_is_better;
  bool timing;   // planner wall time: not reproducible, kept out of toJson
  bool integer;  // written as a JSON integer
  double (*get)(const ScenarioMetrics&);
  void (*set)(ScenarioMetrics&, double);
};

// Every per-scenario figure in the stable CSV column order (timing figures last).
const std::vector<MetricInfo>& metricTable();
std::vector<std::string> metricNames();
const MetricInfo* findMetric(const std::string& name);  // nullptr if unknown

// Non-timing figures; non-finite values are null.
nlohmann::json toJson(const ScenarioMetrics& m);
nlohmann::json toTimingJson(const ScenarioMetrics& m);  // planner_ms_mean, planner_ms_p95
// Inverse of toJson (+ toTimingJson), e.g. to re-aggregate a resumed suite; missing or null
// fields become NaN for real-valued figures and 0 for counts.
ScenarioMetrics scenarioMetricsFromJson(const nlohmann::json& metrics,
                                        const nlohmann::json& timing = nullptr);

// A figure of a toJson-style object as a finite number (booleans count as 0/1); false when it
// is missing, null, not a number or not finite.
bool figureValue(const nlohmann::json& figures, const std::string& name, double& v);

// "name,seed,status,<metricNames()>"; rows without metrics (errors) leave the figures empty.
std::string csvHeader();
std::string csvRow(const std::string& name, long long seed, const std::string& status,
                   const ScenarioMetrics* m);

struct SuiteMetrics {
  int scenarios_ok = 0;
  int scenarios_error = 0;  // runs that did not finish: each still counts in every mean
  double distance_km = 0;   // total over the runs whose distance is known
  // Total collisions / total km; NaN when nothing was driven.
  double collisions_per_km = std::numeric_limits<double>::quiet_NaN();
  double success_rate = std::numeric_limits<double>::quiet_NaN();  // over every run
  int events_skipped_total = 0;
  // metricNames() -> mean over the runs whose value is known (NaN when none is). A failed run
  // always knows driving_score, cls, success (0) and route_completion (as reached, or 0).
  std::map<std::string, double> mean;
};

// A run that did not finish, as the aggregate and compare see it: the figures of its partial
// record (toJson; null when there is none) with driving_score, cls and success set to 0 and
// route_completion kept (0 when unknown).
nlohmann::json failedRunMetrics(const nlohmann::json& partial = nullptr);

// One (scenario, seed) of a suite: toJson figures, toTimingJson figures, and whether it failed.
struct SuiteEntry {
  nlohmann::json metrics, timing;
  bool failed = false;
};

SuiteMetrics aggregate(const std::vector<SuiteEntry>& runs);
SuiteMetrics aggregate(const std::vector<ScenarioMetrics>& ok_runs);

// The non-timing means plus collisions_per_km, success_rate, distance_km, scenarios_ok/_error.
nlohmann::json toJson(const SuiteMetrics& s);
nlohmann::json toTimingJson(const SuiteMetrics& s);  // means of planner_ms_mean/_p95

}  // namespace invd
