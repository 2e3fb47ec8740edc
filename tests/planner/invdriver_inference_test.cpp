// InvDriverPlanner: a plan from six images, mode scores from the shared decoding, debug output
// in world types, checkpoints, errors; the public header stays torch-free.
#include "planner/invdriver/inference.h"
#ifdef TORCH_CHECK
#error "planner/invdriver/inference.h must not include torch"
#endif
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "invdriver_synthetic.h"
#include "planner/invdriver/bench.h"
#include "planner/invdriver/eval/decode.h"
#include "planner/invdriver/model/model.h"  // checkpoints for the tests below
#include "planner/invdriver/train/batch.h"

namespace invd {
namespace {

InvDriverConfig tiny() {
  InvDriverConfig c = synthetic::tinyConfig();
  c.map_points = 20;  // the profile's point count
  return c;
}

Observation observation(const CameraRig& rig, Command cmd) {
  Observation obs;
  obs.speed = 6;
  obs.command = cmd;
  for (const Camera& cam : rig.cameras) {
    CameraImage img;
    img.camera = cam.name;
    img.width = cam.width;
    img.height = cam.height;
    img.rgb.resize(size_t(cam.width) * size_t(cam.height) * 3);
    for (size_t i = 0; i < img.rgb.size(); ++i)
      img.rgb[i] = uint8_t((i * 37 + cam.name.size()) % 251);
    obs.images.push_back(std::move(img));
  }
  return obs;
}

TEST(InvDriverPlanner, PlansAllModesAndTheCommandChoosesOne) {
  const InvDriverConfig c = tiny();
  const CameraRig rig = CameraRig::nuscenes(128, 72);  // images are resized to 64 x 36
  InvDriverPlannerOptions o;
  o.threads = 1;
  o.map_score_threshold = 0;  // show everything
  o.agent_score_threshold = 0;
  InvDriverPlanner planner(c, rig, o);
  EXPECT_TRUE(planner.needsImages());
  EXPECT_GT(planner.parameterCount(), 0);
  const Plan plan = planner.plan(observation(rig, Command::left));
  ASSERT_EQ(plan.modes.size(), 3u);
  for (const auto& m : plan.modes) EXPECT_EQ(m.points.size(), 6u);
  EXPECT_EQ(plan.chosen, int(Command::left));
  for (const auto& m : plan.modes) {  // planModeScores: checked in OpenLoop.PlanModeScores*
    EXPECT_GE(m.score, 0.0);
    EXPECT_LE(m.score, 1.0);
  }
  EXPECT_DOUBLE_EQ(plan.dt, 0.5);
  ASSERT_EQ(plan.debug.map.size(), size_t(c.map_instances));
  EXPECT_EQ(plan.debug.map[0].points.size(), size_t(c.map_points));
  for (const auto& e : plan.debug.map) {
    EXPECT_EQ(e.closed, e.cls == MapClass::ped_crossing);
    for (const auto& p : e.points) {
      EXPECT_GE(p.x(), c.range_x_min);
      EXPECT_LE(p.x(), c.range_x_max);
    }
  }
  ASSERT_EQ(plan.debug.agents.size(), size_t(c.agent_queries));
  ASSERT_EQ(plan.debug.agent_futures.size(), size_t(c.agent_queries));
  EXPECT_EQ(plan.debug.agent_futures[0].size(), size_t(c.motion_modes));
  EXPECT_EQ(plan.debug.agent_futures[0][0].size(), size_t(c.motion_points));
  EXPECT_GT(plan.debug.agents[0].box.length, 0.0);
  EXPECT_GT(planner.lastTiming().model_ms, 0.0);
  // Default thresholds hide the (untrained, low-prior) detections.
  InvDriverPlanner quiet(c, rig, InvDriverPlannerOptions{});
  EXPECT_TRUE(quiet.plan(observation(rig, Command::straight)).debug.map.empty());
}

TEST(InvDriverPlanner, RejectsMissingOrMisSizedImages) {
  const InvDriverConfig c = tiny();
  const CameraRig rig = CameraRig::nuscenes(64, 36);
  InvDriverPlanner planner(c, rig, {});
  Observation obs = observation(rig, Command::straight);
  obs.images.pop_back();
  EXPECT_THROW(planner.plan(obs), std::invalid_argument);
  obs = observation(rig, Command::straight);
  obs.images[2].width = 32;
  EXPECT_THROW(planner.plan(obs), std::invalid_argument);
}

TEST(InvDriverPlanner, LoadsCheckpointsWithTheirConfig) {
  const InvDriverConfig c = tiny();
  const CameraRig rig = CameraRig::nuscenes(64, 36);
  InvDriverPlannerOptions o;
  o.seed = 7;
  o.threads = 1;
  InvDriverPlanner reference(c, rig, o);
  torch::manual_seed(7);
  InvDriverModel model(c);
  const std::string path = std::string(INVD_BINARY_DIR) + "/invdriver_inference_test.ckpt";
  saveCheckpoint(path, model);
  auto loaded = InvDriverPlanner::fromCheckpoint(path, rig, {});
  const Observation obs = observation(rig, Command::right);
  const Plan a = reference.plan(obs), b = loaded->plan(obs);
  for (size_t m = 0; m < a.modes.size(); ++m)
    for (size_t p = 0; p < a.modes[m].points.size(); ++p)
      EXPECT_NEAR((a.modes[m].points[p] - b.modes[m].points[p]).norm(), 0.0, 1e-5);
  InvDriverConfig other = c;
  other.map_instances = 12;
  InvDriverPlannerOptions wrong;
  wrong.checkpoint = path;
  EXPECT_THROW(InvDriverPlanner(other, rig, wrong), std::runtime_error);
  std::remove(path.c_str());
}

double planDistance(const Plan& a, const Plan& b) {
  double d = 0;
  for (size_t m = 0; m < a.modes.size(); ++m)
    for (size_t p = 0; p < a.modes[m].points.size(); ++p)
      d = std::max(d, (a.modes[m].points[p] - b.modes[m].points[p]).norm());
  return d;
}

// temporal_bev: the planner keeps the last call's BEV and fuses it only when that call was the
// previous tick (kMaxTemporalGap); a fresh planner, or a gap, plans from the current images alone.
TEST(InvDriverPlanner, ATemporalModelFusesTheLastTickOnly) {
  InvDriverConfig c = tiny();
  c.temporal_bev = true;
  torch::manual_seed(8);
  InvDriverModel model(c);
  {
    torch::NoGradGuard no_grad;
    model->temporal_fusion->out->weight.normal_(0, 0.2);  // as if trained: not the identity
  }
  const std::string path = std::string(INVD_BINARY_DIR) + "/invdriver_temporal_planner.ckpt";
  saveCheckpoint(path, model);
  const CameraRig rig = CameraRig::nuscenes(64, 36);
  Observation first = observation(rig, Command::straight), now = first;
  for (auto& img : first.images)
    for (auto& v : img.rgb) v = uint8_t(255 - v);  // another scene a tick before
  now.time = 0.5;
  auto alone = InvDriverPlanner::fromCheckpoint(path, rig, {});
  const Plan without = alone->plan(now);
  auto fused = InvDriverPlanner::fromCheckpoint(path, rig, {});
  fused->plan(first);
  EXPECT_GT(planDistance(fused->plan(now), without), 1e-4);
  Observation later = now;
  later.time = 5.0;  // 4.5 s after the last call: not fused
  auto gap = InvDriverPlanner::fromCheckpoint(path, rig, {});
  gap->plan(first);
  gap->plan(now);
  EXPECT_LT(planDistance(gap->plan(later), alone->plan(later)), 1e-5);
  std::remove(path.c_str());
}

// The modes' scores are the decoded output's planModeScores (not a fixed 1 for the command's
// mode and 0 for the others), the points and the chosen mode those of the shared decoding.
TEST(InvDriverPlanner, ScoresEachModeFromTheDecodedOutput) {
  const InvDriverConfig c = tiny();
  const CameraRig rig = CameraRig::nuscenes(64, 36);
  InvDriverPlannerOptions o;
  o.seed = 7;
  o.threads = 1;
  InvDriverPlanner planner(c, rig, o);
  torch::manual_seed(7);
  InvDriverModel model(c);  // the same weights
  model->eval();
  const Observation obs = observation(rig, Command::right);
  const Plan plan = planner.plan(obs);
  torch::NoGradGuard no_grad;
  const ModelInput in = observationInput(obs, rig, c);
  const OpenLoopPrediction want = decodePredictions(model(in), in.command, c).at(0);
  ASSERT_EQ(plan.modes.size(), want.plan_scores.size());
  EXPECT_EQ(plan.chosen, want.chosen);
  for (size_t k = 0; k < plan.modes.size(); ++k) {
    EXPECT_NEAR(plan.modes[k].score, want.plan_scores[k], 1e-5) << "mode " << k;
    EXPECT_GT(plan.modes[k].score, 0.5) << "mode " << k;  // untrained: no confident agent
    for (size_t p = 0; p < plan.modes[k].points.size(); ++p)
      EXPECT_NEAR((plan.modes[k].points[p] - want.plan_modes[k][p]).norm(), 0.0, 1e-5);
  }
}

// Equivalence only: the speed of the two lives in `invdrive bench planner` (tools/bench.cpp).
TEST(InvDriverBench, GroupedAttentionMatchesDense) {
  const auto r = benchIntraAttention(20, 20, 32, 4, 1, 3);
  EXPECT_LT(r.max_abs_diff, 1e-4);
}

// The unmasked layer's training benchmark times two paths that give the same gradients: its
// 200 keys take the own kernel, which must agree with LibTorch's stored scores.
TEST(InvDriverBench, FullAttentionTrainingPathsAgree) {
  const auto r = benchFullAttentionTraining(10, 20, 2, 1, 2);
  EXPECT_LT(r.max_grad_diff, 1e-4);
  EXPECT_GT(r.own_ms, 0);
  EXPECT_GT(r.torch_ms, 0);
  EXPECT_EQ(r.iterations, 2);
}

// The masked-vs-unmasked call comparison really runs two attention modes: unmasked layers see
// every instance, so the same weights plan differently. With the intra layers off, the two are
// the same model.
TEST(InvDriverBench, MaskedAndUnmaskedCallsAreDifferentModels) {
  const auto r = benchAttentionModes(tiny(), 1, 2, 1);
  EXPECT_GT(r.plan_difference, 1e-4);
  EXPECT_GT(r.masked_ms_mean, 0);
  EXPECT_GT(r.unmasked_ms_mean, 0);
  InvDriverConfig no_intra = tiny();
  no_intra.perception_intra = no_intra.prediction_intra = no_intra.planning_intra = false;
  EXPECT_LT(benchAttentionModes(no_intra, 1, 1, 1).plan_difference, 1e-6);
}

}  // namespace
}  // namespace invd
