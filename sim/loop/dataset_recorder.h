// Turns a sumo-expert rollout into dataset samples: every keyframe (0.5 s) the six rendered
// views, ego status, command and future, and the map and agent labels in the perception range.
#pragma once

#include "planner/dataset.h"
#include "planner/labelled_planner.h"
#include "render/scene_renderer.h"
#include "sim/collision/drivable_area.h"
#include "sim/loop/scenario_runner.h"

namespace invd {

struct DatasetOptions {
  int keyframe_ticks = 5;  // 0.5 s at 0.1 s steps
  int jpeg_quality = 90;
  bool images = true;  // false: no views are rendered or stored (jpeg stays empty)
  // With images that the recorder renders itself: each camera's depth pooled at this stride
  // (poolDepth; 8 = the stride-8 feature level of a 4-stage backbone), 0 for none.
  int depth_stride = 8;
};

// Runs the scenario with SUMO driving the ego and records one sample per keyframe.
Shard recordExpertRollout(const RunContext& ctx, SceneRenderer& renderer, const CameraRig& rig,
                          const DatasetOptions& options = {});

// On-policy data: runs the scenario with the mixture planner driving and records one sample per
// planning call (ctx.loop.replan_period apart; keep it at the 0.5 s keyframe rate) from the
// state it planned in, labelled with the teacher's plan; agent futures come from the rollout.
// ctx.cameras must be set when the learner needs images (they are reused for the sample).
Shard recordMixtureRollout(const RunContext& ctx, LabelledPlanner& planner, SceneRenderer& renderer,
                           const CameraRig& rig, const DatasetOptions& options = {});

// The labels of one keyframe (no images, no futures): what a sample holds about the scene now.
DatasetSample labelScene(const Scene& scene, const ExtractedMap& map);

// DatasetSample::drivable around an ego pose: each cell's centre tested against the area.
// Recorded with the images (the dense perception targets), not for image-free data.
std::vector<uint8_t> drivableMask(const DrivableAreaIndex& area, const Pose2& ego);

// Seeded per-scenario variation for data diversity: traffic density and lighting.
ScenarioSpec varyScenario(const ScenarioSpec& spec, int seed);

}  // namespace invd
