#include "tools/bench_loop.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "planner/invdriver/inference.h"
#include "render/scene_renderer.h"
#include "sim/loop/scenario_runner.h"
#include "sim/metrics/scenario_metrics.h"
#include "sim/traffic/map_extraction.h"
#include "tools/suite/run_one.h"

namespace invd {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void runCase(const LoopBenchOptions& o, const std::string& weights, LoopBenchCase& c) {
  for (const std::string& name : o.scenarios) {
    const auto t0 = Clock::now();
    ScenarioSpec spec = loadScenario(o.root + "/scenarios/" + name);
    spec.duration = std::min(spec.duration, o.max_duration);
    const RoadNetwork net = RoadNetwork::load(spec.map_path);
    resolveAndCheck(spec, net);
    const ExtractedMap map = extractMap(net);
    LoopConfig loop;
    loop.replan_period = c.replan_period;
    loop.on_collision = "continue";
    loop.route_deviation_time = spec.duration;
    RunContext ctx{spec, net, map, 0, loop, false};
    SceneRenderer renderer(renderConfigFor(spec, CameraRig::nuscenes()));
    renderer.setStaticMap(map.elements, map.drivable);
    const CameraRig rig = renderer.config().rig();
    ctx.cameras = [&renderer, rig](const Scene& s) { return renderer.render(s, rig); };
    InvDriverPlannerOptions po;
    po.threads = o.threads;
    auto planner = InvDriverPlanner::fromCheckpoint(weights, rig, po);
    const RunRecord rec = runClosedLoop(ctx, *planner);
    const auto t_metrics = Clock::now();
    const ScenarioMetrics m = computeMetrics(rec);
    c.metrics += secondsSince(t_metrics) * 1000;
    c.driving_score_sum += m.driving_score;
    ++c.scenarios;
    c.wall_s += secondsSince(t0);
    c.sim_s += double(rec.ticks.size()) * rec.dt;
    c.ticks += int(rec.ticks.size());
    c.plans += int(rec.planner_ms.size());
    c.sumo += rec.stage_ms.sumo;
    c.render += rec.stage_ms.render;
    c.planner += rec.stage_ms.planner;
    c.control += rec.stage_ms.control;
    c.collision += rec.stage_ms.collision;
    // Progress on stderr: stdout carries the table or the JSON.
    std::fprintf(stderr, "bench loop: %s, replanning every %.1f s: %zu ticks in %.1f s wall\n",
                 name.c_str(), c.replan_period, rec.ticks.size(), secondsSince(t0));
  }
  const double staged = c.sumo + c.render + c.planner + c.control + c.collision + c.metrics;
  c.other = c.wall_s * 1000 - staged;
  for (double* v : {&c.sumo, &c.render, &c.planner, &c.control, &c.collision, &c.metrics, &c.other})
    *v /= std::max(c.ticks, 1);
}

}  // namespace

std::vector<LoopBenchCase> benchLoop(const LoopBenchOptions& o) {
  const std::string weights =
      o.weights.empty() ? o.root + "/planner/weights/invdriver-masked.pt" : o.weights;
  std::vector<LoopBenchCase> cases;
  for (double period : {0.5, 0.1}) {
    LoopBenchCase c;
    c.replan_period = period;
    runCase(o, weights, c);
    cases.push_back(c);
  }
  return cases;
}

nlohmann::json toJson(const std::vector<LoopBenchCase>& cases, const LoopBenchOptions& o) {
  nlohmann::json j;
  j["scenarios"] = o.scenarios;
  j["threads"] = o.threads;
  for (const LoopBenchCase& c : cases) {
    const std::string key = c.replan_period > 0.15 ? "replan_0.5s" : "replan_every_tick";
    j["loop_realtime_factor_" + key] = c.realtimeFactor();
    j["stages_ms_per_tick_" + key] = {{"sumo", c.sumo},           {"render", c.render},
                                      {"planner", c.planner},     {"control", c.control},
                                      {"collision", c.collision}, {"metrics", c.metrics},
                                      {"other", c.other}};
    j["sim_seconds_" + key] = c.sim_s;
    j["wall_seconds_" + key] = c.wall_s;
    j["planning_calls_" + key] = c.plans;
    j["mean_driving_score_" + key] = c.driving_score_sum / std::max(c.scenarios, 1);
  }
  return j;
}

std::string loopBenchMarkdown(const std::vector<LoopBenchCase>& cases) {
  std::string s =
      "| replan | realtime factor | ticks | plans | SUMO | render | planner | control "
      "| collision | metrics | other | ms per tick |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char buf[320];
  for (const LoopBenchCase& c : cases) {
    const double total = c.wall_s * 1000 / std::max(c.ticks, 1);
    auto pct = [total](double v) { return 100.0 * v / std::max(total, 1e-9); };
    std::snprintf(buf, sizeof buf,
                  "| %.1f s | %.2f× | %d | %d | %.2f (%.0f %%) | %.2f (%.0f %%) | %.2f (%.0f %%) "
                  "| %.3f | %.3f | %.3f | %.2f (%.0f %%) | %.2f |\n",
                  c.replan_period, c.realtimeFactor(), c.ticks, c.plans, c.sumo, pct(c.sumo),
                  c.render, pct(c.render), c.planner, pct(c.planner), c.control, c.collision,
                  c.metrics, c.other, pct(c.other), total);
    s += buf;
  }
  return s;
}

}  // namespace invd
