// Runs one scenario in closed loop in this process: SUMO traffic, the planner every replan
// period, the controller and bicycle model every tick, infraction checks, and the run record.
#pragma once

#include <functional>
#include <string>

#include "planner/planner.h"
#include "sim/loop/config.h"
#include "sim/metrics/records.h"
#include "sim/traffic/map_extraction.h"

namespace invd {

// What an observer sees after every tick (videos, logs, datasets).
struct TickView {
  const Scene& scene;
  const Plan* plan;         // the latest plan (null before the first, and for sumo-expert)
  const Pose2* plan_pose;   // the ego pose that plan was made at
  double plan_ms;           // wall time of the latest planning call
  const TickRecord& record;
};
using TickObserver = std::function<void(const TickView&)>;

struct ScenarioRun {
  RunRecord record;
  std::string status = "ok";  // ok | error
  std::string error;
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

// Runs the scenario with the planner. Throws std::runtime_error on SUMO or planner failure.
RunRecord runClosedLoop(const RunContext& ctx, Planner& planner, const TickObserver& observer = {});

// The whole job of a child process: expert reference (unless the planner is the expert),
// then the planner's run; errors become status "error".
ScenarioRun runScenario(const RunContext& ctx, Planner& planner, const TickObserver& observer = {});

}  // namespace invd
