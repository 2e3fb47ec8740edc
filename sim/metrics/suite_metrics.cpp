#include "sim/metrics/suite_metrics.h"

#include <cmath>
#include <cstdio>

namespace invd {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// clang-format off
#define INVD_METRIC(field, lower, timing, integer)                                     \
  MetricInfo{#field, lower, timing, integer,                                           \
             [](const ScenarioMetrics& m) { return static_cast<double>(m.field); },    \
             [](ScenarioMetrics& m, double v) { m.field = static_cast<decltype(m.field)>(v); }}
// clang-format on

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json value(const MetricInfo& info, const ScenarioMetrics& m) {
  const double v = info.get(m);
  if (info.integer && std::isfinite(v)) return static_cast<long long>(std::llround(v));
  return number(v);
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void readInto(const nlohmann::json& j, bool timing, ScenarioMetrics& m) {
  for (const MetricInfo& info : metricTable()) {
    if (info.timing != timing) continue;
    const bool present = j.is_object() && j.contains(info.name);
    const nlohmann::json& v = present ? j.at(info.name) : nlohmann::json();
    if (v.is_boolean())
      info.set(m, v.get<bool>() ? 1.0 : 0.0);
    else if (v.is_number())
      info.set(m, v.get<double>());
    else
      info.set(m, info.integer ? 0.0 : kNaN);
  }
}

double meanOf(const SuiteMetrics& s, const char* name) {
  const auto it = s.mean.find(name);
  return it == s.mean.end() ? kNaN : it->second;
}

}  // namespace

const std::vector<MetricInfo>& metricTable() {
  static const std::vector<MetricInfo> table = {
      INVD_METRIC(driving_score, false, false, false),
      INVD_METRIC(cls, false, false, false),
      INVD_METRIC(success, false, false, true),
      INVD_METRIC(route_completion, false, false, false),
      INVD_METRIC(progress_ratio, false, false, false),
      INVD_METRIC(progress_m, false, false, false),
      INVD_METRIC(collisions, true, false, true),
      INVD_METRIC(collisions_vehicle, true, false, true),
      INVD_METRIC(collisions_pedestrian, true, false, true),
      INVD_METRIC(at_fault_collisions, true, false, true),
      INVD_METRIC(off_road, true, false, true),
      INVD_METRIC(off_road_fraction, true, false, false),
      INVD_METRIC(off_road_events, true, false, true),
      INVD_METRIC(red_light, true, false, true),
      INVD_METRIC(min_ttc, false, false, false),
      INVD_METRIC(comfort, false, false, false),
      INVD_METRIC(oscillation, true, false, false),
      INVD_METRIC(speed_compliance, false, false, false),
      INVD_METRIC(distance_m, false, false, false),
      INVD_METRIC(planner_ms_mean, true, true, false),
      INVD_METRIC(planner_ms_p95, true, true, false),
  };
#undef INVD_METRIC
  return table;
}

std::vector<std::string> metricNames() {
  std::vector<std::string> names;
  for (const MetricInfo& info : metricTable()) names.emplace_back(info.name);
  return names;
}

const MetricInfo* findMetric(const std::string& name) {
  for (const MetricInfo& info : metricTable())
    if (name == info.name) return &info;
  return nullptr;
}

nlohmann::json toJson(const ScenarioMetrics& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricInfo& info : metricTable())
    if (!info.timing) j[info.name] = value(info, m);
  return j;
}

nlohmann::json toTimingJson(const ScenarioMetrics& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricInfo& info : metricTable())
    if (info.timing) j[info.name] = value(info, m);
  return j;
}

ScenarioMetrics scenarioMetricsFromJson(const nlohmann::json& metrics,
                                        const nlohmann::json& timing) {
  ScenarioMetrics m;
  readInto(metrics, false, m);
  readInto(timing, true, m);
  return m;
}

std::string csvHeader() {
  std::string s = "name,seed,status";
  for (const MetricInfo& info : metricTable()) s += std::string(",") + info.name;
  return s;
}

std::string csvRow(const std::string& name, long long seed, const std::string& status,
                   const ScenarioMetrics* m) {
  std::string s = csvField(name) + "," + std::to_string(seed) + "," + csvField(status);
  for (const MetricInfo& info : metricTable()) {
    s += ",";
    const double v = m ? info.get(*m) : kNaN;
    if (!std::isfinite(v)) continue;
    char buf[32];
    if (info.integer)
      std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(std::llround(v)));
    else
      std::snprintf(buf, sizeof buf, "%.10g", v);
    s += buf;
  }
  return s;
}

SuiteMetrics aggregate(const std::vector<ScenarioMetrics>& ok_runs, int scenarios_error) {
  SuiteMetrics s;
  s.scenarios_ok = static_cast<int>(ok_runs.size());
  s.scenarios_error = scenarios_error;
  for (const MetricInfo& info : metricTable()) {
    double sum = 0;
    int n = 0;
    for (const ScenarioMetrics& m : ok_runs) {
      const double v = info.get(m);
      if (std::isfinite(v)) sum += v, ++n;
    }
    s.mean[info.name] = n > 0 ? sum / n : kNaN;
  }
  double collisions = 0, successes = 0;
  for (const ScenarioMetrics& m : ok_runs) {
    s.distance_km += m.distance_m / 1000.0;
    collisions += m.collisions;
    successes += m.success;
  }
  if (s.distance_km > 1e-9) s.collisions_per_km = collisions / s.distance_km;
  if (!ok_runs.empty()) s.success_rate = successes / ok_runs.size();
  return s;
}

nlohmann::json toJson(const SuiteMetrics& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricInfo& info : metricTable())
    if (!info.timing) j[info.name] = number(meanOf(s, info.name));
  j["collisions_per_km"] = number(s.collisions_per_km);
  j["success_rate"] = number(s.success_rate);
  j["distance_km"] = number(s.distance_km);
  j["scenarios_ok"] = s.scenarios_ok;
  j["scenarios_error"] = s.scenarios_error;
  return j;
}

nlohmann::json toTimingJson(const SuiteMetrics& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricInfo& info : metricTable())
    if (info.timing) j[info.name] = number(meanOf(s, info.name));
  return j;
}

}  // namespace invd
