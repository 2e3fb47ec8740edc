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

// "name,seed,status,<metricNames()>"; rows without metrics (errors) leave the figures empty.
std::string csvHeader();
std::string csvRow(const std::string& name, long long seed, const std::string& status,
                   const ScenarioMetrics* m);

struct SuiteMetrics {
  int scenarios_ok = 0;
  int scenarios_error = 0;
  double distance_km = 0;  // total over ok scenarios
  // Total collisions / total km; NaN when nothing was driven.
  double collisions_per_km = std::numeric_limits<double>::quiet_NaN();
  double success_rate = std::numeric_limits<double>::quiet_NaN();  // over ok scenarios
  // metricNames() -> mean over the ok scenarios whose value is finite (NaN when none is).
  std::map<std::string, double> mean;
};

SuiteMetrics aggregate(const std::vector<ScenarioMetrics>& ok_runs, int scenarios_error = 0);

// The non-timing means plus collisions_per_km, success_rate, distance_km, scenarios_ok/_error.
nlohmann::json toJson(const SuiteMetrics& s);
nlohmann::json toTimingJson(const SuiteMetrics& s);  // means of planner_ms_mean/_p95

}  // namespace invd
