// Runs one scenario in closed loop in this process: SUMO traffic, the planner every replan
// period, the controller and bicycle model every tick, infraction checks, and the run record.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include "planner/planner.h"
#include "sim/loop/config.h"
#include "sim/metrics/records.h"
#include "sim/traffic/map_extraction.h"

namespace invd {

// What an observer sees after every tick (videos, logs, datasets).
struct TickView {
  const Scene& scene;
  const Plan* plan;        // the latest plan (null before the first, and for sumo-expert)
  const Pose2* plan_pose;  // the ego pose that plan was made at
  double plan_ms;          // wall time of the latest planning call
  const TickRecord& record;
};
using TickObserver = std::function<void(const TickView&)>;

struct ScenarioRun {
  RunRecord record;           // as far as it got, when the run failed
  std::string status = "ok";  // ok | error
  std::string error;
  std::string error_kind;  // planner | simulator (the suite runner adds timeout and crash)
};

// A planner's plan() threw: the message says what it threw.
struct PlannerError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunContext {
  const ScenarioSpec& spec;
  const RoadNetwork& net;
  const ExtractedMap& map;
  int seed = 0;
  const LoopConfig& loop;
  bool scene_map = false;  // fill Scene::map every tick
  // The six camera views of a scene, for planners that need images (the renderer).
  std::function<std::vector<CameraImage>(const Scene&)> cameras = {};
};

// Runs the scenario with the planner until an ended_by rule ends it, filling `rec` as it goes
// (so a run that fails keeps what it had reached). Throws PlannerError when the planner throws,
// std::runtime_error on SUMO failure.
void runClosedLoop(const RunContext& ctx, Planner& planner, RunRecord& rec,
                   const TickObserver& observer = {});
RunRecord runClosedLoop(const RunContext& ctx, Planner& planner, const TickObserver& observer = {});

// The whole job of a child process: expert reference (unless the planner is the expert),
// then the planner's run; errors become status "error".
ScenarioRun runScenario(const RunContext& ctx, Planner& planner, const TickObserver& observer = {});

}  // namespace invd
