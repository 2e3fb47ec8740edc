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
      INVD_METRIC(wrong_way, true, false, true),
      INVD_METRIC(wrong_way_m, true, false, false),
      INVD_METRIC(wrong_way_1s_max_m, true, false, false),
      INVD_METRIC(events_skipped, true, false, true),
      INVD_METRIC(planner_faults, true, false, true),
      INVD_METRIC(planner_fault_rate, true, false, false),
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

nlohmann::json failedRunMetrics(const nlohmann::json& partial) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricInfo& info : metricTable())
    if (!info.timing)
      j[info.name] = partial.is_object() && partial.contains(info.name) ? partial.at(info.name)
                                                                        : nlohmann::json();
  for (const char* zero : {"driving_score", "cls", "success"}) j[zero] = 0;
  if (!j["route_completion"].is_number()) j["route_completion"] = 0.0;
  return j;
}

bool figureValue(const nlohmann::json& figures, const std::string& name, double& v) {
  if (!figures.is_object() || !figures.contains(name)) return false;
  const nlohmann::json& x = figures.at(name);
  if (x.is_boolean())
    v = x.get<bool>() ? 1.0 : 0.0;
  else if (x.is_number())
    v = x.get<double>();
  else
    return false;
  return std::isfinite(v);
}

SuiteMetrics aggregate(const std::vector<SuiteEntry>& runs) {
  SuiteMetrics s;
  for (const SuiteEntry& r : runs) ++(r.failed ? s.scenarios_error : s.scenarios_ok);
  auto known = [](const SuiteEntry& r, const MetricInfo& info, double& v) {
    return figureValue(info.timing ? r.timing : r.metrics, info.name, v);
  };
  for (const MetricInfo& info : metricTable()) {
    double sum = 0, v = 0;
    int n = 0;
    for (const SuiteEntry& r : runs)
      if (known(r, info, v)) sum += v, ++n;
    s.mean[info.name] = n > 0 ? sum / n : kNaN;
  }
  const MetricInfo& distance = *findMetric("distance_m");
  const MetricInfo& collisions = *findMetric("collisions");
  const MetricInfo& skipped = *findMetric("events_skipped");
  double hits = 0;
  for (const SuiteEntry& r : runs) {
    double km = 0, c = 0, e = 0;
    if (known(r, skipped, e)) s.events_skipped_total += int(e);
    if (!known(r, distance, km) || !known(r, collisions, c)) continue;
    s.distance_km += km / 1000.0;
    hits += c;
  }
  if (s.distance_km > 1e-9) s.collisions_per_km = hits / s.distance_km;
  s.success_rate = meanOf(s, "success");
  return s;
}

SuiteMetrics aggregate(const std::vector<ScenarioMetrics>& ok_runs) {
  std::vector<SuiteEntry> runs;
  for (const ScenarioMetrics& m : ok_runs) runs.push_back({toJson(m), toTimingJson(m), false});
  return aggregate(runs);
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
  j["events_skipped_total"] = s.events_skipped_total;
  return j;
}

nlohmann::json toTimingJson(const SuiteMetrics& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricInfo& info : metricTable())
    if (info.timing) j[info.name] = number(meanOf(s, info.name));
  return j;
}

}  // namespace invd
