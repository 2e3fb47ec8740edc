// One (scenario, seed) run with every file `invdrive run-one` leaves: the result JSON, the
// per-tick log, the video, the trace and BEV thumbnail. Shared by run-one and Python run_suite.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planner/planner.h"
#include "render/scene_renderer.h"
#include "sim/loop/config.h"
#include "sim/traffic/scenario.h"

namespace invd {

// The renderer settings of a scenario's render block for the rig's resolution.
RenderConfig renderConfigFor(const ScenarioSpec& spec, const CameraRig& rig);

struct RunOneOptions {
  std::string out;  // result JSON in DIR/scenarios/ (logs, videos, traces go to DIR); empty: print
  LoopConfig loop;
  int seed = -1;  // < 0: the scenario's own
  bool log = false, video = false;
  int video_every = 1;
  // The run's cameras: the renderer draws these for the video and an image planner, which must
  // have been built with this same rig (one object per run, DESIGN.md).
  CameraRig rig = CameraRig::nuscenes();
};

// Runs the scenario (already checked by resolveAndCheck against net) and writes its files:
// 0 when the run is ok, 1 when it failed, 2 when the renderer cannot start.
int runOne(const ScenarioSpec& spec, const RoadNetwork& net, Planner& planner,
           const RunOneOptions& options);

}  // namespace invd
