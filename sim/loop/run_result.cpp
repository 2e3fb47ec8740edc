// scenarioResult and scenarioClasses (run_result.h).
#include "sim/loop/run_result.h"

#include <cmath>

#include "sim/metrics/scenario_metrics.h"
#include "sim/metrics/suite_metrics.h"

namespace invd {

namespace {

nlohmann::json eventsJson(const std::vector<EventOutcome>& events) {
  nlohmann::json out = nlohmann::json::array();
  for (const EventOutcome& e : events) {
    nlohmann::json j{{"index", e.index},
                     {"type", e.type},
                     {"at", e.at},
                     {"status", e.applied ? "applied" : "skipped"},
                     {"time", std::round(e.time * 1000) / 1000}};
    if (e.applied)
      j["agent"] = e.agent;
    else
      j["reason"] = e.reason;
    out.push_back(j);
  }
  return out;
}

}  // namespace

nlohmann::json scenarioResult(const std::string& name, int seed, const ScenarioRun& run) {
  const ScenarioMetrics m = computeMetrics(run.record);
  const bool ok = run.status == "ok";
  nlohmann::json j;
  j["name"] = name;
  j["seed"] = seed;
  j["status"] = ok ? "ok" : "error";
  if (!ok) {
    j["error_kind"] = run.error_kind.empty() ? "simulator" : run.error_kind;
    j["error"] = run.error;
  }
  j["ended_by"] = ok ? run.record.ended_by : "error";
  j["metrics"] = ok ? toJson(m) : failedRunMetrics(run.record.ticks.empty() ? nullptr : toJson(m));
  j["route_length_m"] = std::round(run.record.route_length * 1000) / 1000;
  j["route_completed"] = run.record.route_completed;
  j["ticks"] = run.record.ticks.size();
  j["events"] = eventsJson(run.record.events);
  if (run.record.planner_faults > 0) j["first_planner_fault"] = run.record.first_fault;
  j["timing"] = toTimingJson(m);
  return j;
}

std::vector<std::string> scenarioClasses(const ScenarioSpec& spec, const RoadNetwork& net) {
  std::vector<std::string> out;
  const auto& route = spec.ego.route.edges;
  bool turns = false;
  for (size_t i = 0; i + 1 < route.size(); ++i)
    for (const NetConnection& c : net.connectionsFrom(route[i]))
      turns =
          turns || (c.to == route[i + 1] && std::string("lrLR").find(c.dir) != std::string::npos);
  if (turns) out.push_back("turn");
  auto has = [&](const char* type) {
    for (const auto& e : spec.events)
      if (e.type == type) return true;
    return false;
  };
  if (has("brake")) out.push_back("braking_lead");
  if (has("cut_in")) out.push_back("cut_in");
  if (has("pedestrian_crossing") || spec.traffic.pedestrians_per_hour > 0)
    out.push_back("pedestrian");
  return out;
}

}  // namespace invd
