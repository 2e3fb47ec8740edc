// InVDriver on ground-truth perception: built without backbone and BEV, plans from a hand-made
// scene and reads it (an agent moved in front of the ego moves the plan, an empty slot does
// not), plans in the route's frame when asked, trains on motion and planning only, decodes no
// image, and its noise is seeded.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "planner/invdriver/model/model.h"
#include "planner/invdriver/model/perception_noise.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/losses.h"
#include "planner/invdriver/train/trainee.h"
#include "tests/planner/invdriver_synthetic.h"

namespace invd {
namespace {

InvDriverConfig gtConfig() {
  InvDriverConfig c = synthetic::tinyConfig();
  c.perception = "ground_truth";
  return c;
}

ModelInput inputOf(const DatasetSample& s, const InvDriverConfig& c) {
  return groundTruthInput(s, c, 0);
}

TEST(GtPerception, BuildsWithoutBackboneAndBevAndPlansFromAScene) {
  torch::manual_seed(0);
  InvDriverModel model(gtConfig());
  EXPECT_TRUE(model->backbone.is_empty());
  EXPECT_TRUE(model->bev_encoder.is_empty());
  EXPECT_TRUE(model->map_decoder.is_empty());
  EXPECT_TRUE(model->agent_decoder.is_empty());
  for (const auto& p : model->named_parameters())
    EXPECT_EQ(p.key().rfind("backbone", 0), std::string::npos) << p.key();
  model->eval();
  torch::NoGradGuard no_grad;
  const DatasetSample s = synthetic::syntheticSample(1, 32, 18);
  const ModelOutput out = model->forward(inputOf(s, model->config()));
  EXPECT_FALSE(out.bev.defined());
  EXPECT_EQ(out.plan.sizes(), torch::IntArrayRef({1, 3, 6, 2}));
  EXPECT_TRUE(torch::isfinite(out.plan).all().item<bool>());
  // The debug outputs are the scene itself: the lead's box, its class scored high.
  EXPECT_NEAR(out.agent_boxes[0][0][0].item<double>(), s.agents[0].box.x, 1e-5);
  EXPECT_GT(out.agent_logits[0][0][int64_t(AgentClass::car)].item<double>(), 5.0);
}

TEST(GtPerception, ThePlanChangesWhenAnAgentMovesInFrontOfTheEgo) {
  torch::manual_seed(1);
  InvDriverModel model(gtConfig());
  model->eval();
  torch::NoGradGuard no_grad;
  DatasetSample s = synthetic::syntheticSample(2, 32, 18);
  const auto before = model->forward(inputOf(s, model->config())).plan_chosen;
  s.agents[1].box.x = 6.0;  // the pedestrian steps in front of the ego
  s.agents[1].box.y = 0.0;
  const auto after = model->forward(inputOf(s, model->config())).plan_chosen;
  EXPECT_GT((after - before).abs().max().item<double>(), 1e-5);
}

TEST(GtPerception, EmptySlotsAreMaskedOut) {
  torch::manual_seed(2);
  InvDriverModel model(gtConfig());
  model->eval();
  torch::NoGradGuard no_grad;
  const DatasetSample s = synthetic::syntheticSample(0, 32, 18);
  ModelInput in = inputOf(s, model->config());
  ASSERT_EQ(in.gt.agent_labels.size(1), 2);  // slots for what the scene holds
  ASSERT_EQ(in.gt.map_labels.size(1), 5);
  const auto plan = model->forward(in).plan;
  // Three more agent slots and two more map slots, empty (label -1) but full of garbage.
  in.gt.agent_boxes = torch::cat({in.gt.agent_boxes, torch::full({1, 3, 8}, 3.0)}, 1);
  in.gt.agent_labels = torch::cat({in.gt.agent_labels, torch::full({1, 3}, int64_t(-1))}, 1);
  in.gt.map_points = torch::cat({in.gt.map_points, torch::full({1, 2, 8, 2}, -4.0)}, 1);
  in.gt.map_labels = torch::cat({in.gt.map_labels, torch::full({1, 2}, int64_t(-1))}, 1);
  EXPECT_LT((model->forward(in).plan - plan).abs().max().item<double>(), 1e-5);
}

TEST(GtPerception, TrainsMotionAndPlanningAndDecodesNoImage) {
  torch::manual_seed(3);
  const InvDriverConfig c = gtConfig();
  auto trainee = makeInvDriverTrainee(c);
  EXPECT_FALSE(trainee->needsImages());
  Shard shard;
  shard.scenario = "gt";
  shard.rig = synthetic::syntheticRig(32, 18);
  for (int k = 0; k < 2; ++k) {
    shard.samples.push_back(synthetic::syntheticSample(k, 32, 18));
    for (auto& jpeg : shard.samples.back().jpeg) jpeg.assign(16, 0xAB);  // decoding would throw
  }
  std::vector<SampleRef> refs{{&shard, &shard.samples[0]}, {&shard, &shard.samples[1]}};
  EXPECT_THROW(makeBatch(refs, c, true), std::exception);  // the images are not JPEGs
  const Batch b = makeBatch(refs, c, trainee->needsImages());
  EXPECT_FALSE(b.input.images.defined());
  const LossTerms t = trainee->losses(b, true);
  for (const auto& name : trainee->terms()) EXPECT_TRUE(t.count(name)) << name;
  EXPECT_FALSE(t.count("map_cls"));
  EXPECT_FALSE(t.count("det_cls"));
  EXPECT_GT(t.at("motion_reg").item<double>(), 0.0);
  t.at("total").backward();
  auto& module = trainee->module();
  bool encoder_grad = false;
  for (const auto& p : module.named_parameters())
    if (p.key().rfind("gt_perception.agent_mlp", 0) == 0 && p.value().grad().defined())
      encoder_grad = encoder_grad || p.value().grad().abs().sum().item<double>() > 0;
  EXPECT_TRUE(encoder_grad);
}

// route_frame: the head's outputs are arc length and offset along the route ahead, so a head
// that says "5 m further, no offset" at every step plans exactly through the route's points, on
// a bend as on a straight road; without route_points the config is refused.
TEST(GtPerception, InTheRouteFrameAPlanOfZeroOffsetRunsThroughTheRoutePoints) {
  InvDriverConfig c = gtConfig();
  c.route_points = true;
  c.route_frame = true;
  torch::manual_seed(3);
  InvDriverModel model(c);
  model->eval();
  torch::NoGradGuard no_grad;
  auto& fc2 = model->planning_head->head->fc2;
  fc2->weight.zero_();
  fc2->bias.copy_(torch::tensor({5.0f, 0.0f}));
  DatasetSample s = synthetic::syntheticSample(2, 32, 18);
  Vec2 at(0, 0);  // 5 m chords from the ego origin, turning left by 0.3 rad each
  for (int k = 0; k < 6; ++k) {
    at += 5.0 * Vec2(std::cos(0.3 * k), std::sin(0.3 * k));
    s.route.push_back(at);
  }
  const ModelInput in = inputOf(s, c);
  const auto plan = model->forward(in).plan;  // (1, 3, 6, 2)
  for (int64_t m = 0; m < plan.size(1); ++m)
    EXPECT_TRUE(torch::allclose(plan[0][m], in.route[0], 1e-3, 1e-3)) << plan[0][m];
  InvDriverConfig bad = gtConfig();
  bad.route_frame = true;  // without route_points
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

TEST(GtPerception, ACheckpointOfGroundTruthPerceptionDoesNotLoadIntoACameraModel) {
  const std::string dir = synthetic::tempDir("gt_ckpt");
  InvDriverModel gt(gtConfig());
  saveCheckpoint(dir + "/gt.pt", gt);
  EXPECT_EQ(readCheckpointConfig(dir + "/gt.pt").perception, "ground_truth");
  InvDriverModel camera(synthetic::tinyConfig());
  EXPECT_THROW(loadCheckpoint(dir + "/gt.pt", camera), std::runtime_error);
  InvDriverModel again(gtConfig());
  EXPECT_NO_THROW(loadCheckpoint(dir + "/gt.pt", again));
}

TEST(PerceptionNoise, IsSeededAndOffByDefault) {
  const DatasetSample s = synthetic::syntheticSample(3, 32, 18);
  PerceptionNoiseConfig off;
  EXPECT_FALSE(anyNoise(off));
  EXPECT_EQ(perceiveWithNoise(s, off, 7).agents[0].box.x, s.agents[0].box.x);
  PerceptionNoiseConfig n;
  n.position = 0.5;
  n.heading = 0.1;
  n.false_agents = 3;
  n.map_points = 0.2;
  n.seed = 4;
  const DatasetSample a = perceiveWithNoise(s, n, 7), b = perceiveWithNoise(s, n, 7);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (size_t i = 0; i < a.agents.size(); ++i) {
    EXPECT_EQ(a.agents[i].box.x, b.agents[i].box.x);
    EXPECT_EQ(a.agents[i].box.yaw, b.agents[i].box.yaw);
  }
  EXPECT_EQ(a.map[0].points[3], b.map[0].points[3]);
  EXPECT_NE(a.agents[0].box.x, s.agents[0].box.x);
  // The future moves with the reported centre: the motion target is unchanged.
  EXPECT_NEAR(a.agents[0].future[2].x() - a.agents[0].box.x,
              s.agents[0].future[2].x() - s.agents[0].box.x, 1e-9);
  n.seed = 5;
  EXPECT_NE(perceiveWithNoise(s, n, 7).agents[0].box.x, a.agents[0].box.x);
  PerceptionNoiseConfig miss_all;
  miss_all.miss = 1.0;
  EXPECT_TRUE(perceiveWithNoise(s, miss_all, 7).agents.empty());
}

}  // namespace
}  // namespace invd
