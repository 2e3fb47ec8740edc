// InVDriver losses: matching losses vanish on permuted ground truth, the planning constraints act
// on a hand-made colliding sample, and the full loss runs end to end.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "invdriver_synthetic.h"
#include "planner/invdriver/model/layers.h"
#include "planner/invdriver/train/losses.h"
#include "sim/world/types.h"

namespace invd {
namespace {

constexpr int64_t kP = 20;

InvDriverConfig smallConfig() {
  InvDriverConfig c = synthetic::tinyConfig();
  c.map_points = kP;
  c.map_layers = 2;  // aux losses
  c.det_layers = 2;
  c.loss.aux_layers = true;
  return c;
}

// A straight line from a to b with kP points.
torch::Tensor line(double ax, double ay, double bx, double by) {
  auto s = torch::linspace(0, 1, kP).unsqueeze(1);
  return torch::cat({ax + (bx - ax) * s, ay + (by - ay) * s}, 1);
}

// kP points around a 4 x 2 m rectangle centred at (cx, cy), counter-clockwise.
torch::Tensor rectangle(double cx, double cy) {
  std::vector<float> xy;
  const double corners[5][2] = {{2, 1}, {-2, 1}, {-2, -1}, {2, -1}, {2, 1}};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 5; ++k) {
      const double f = k / 5.0;
      xy.push_back(float(cx + corners[side][0] + f * (corners[side + 1][0] - corners[side][0])));
      xy.push_back(float(cy + corners[side][1] + f * (corners[side + 1][1] - corners[side][1])));
    }
  return torch::tensor(xy).view({kP, 2});
}

TEST(InvDriverLosses, EquivalentOrderings) {
  auto pts = torch::arange(8, torch::kFloat).view({1, 4, 2});
  auto poly = equivalentOrderings(pts, torch::tensor({true}));
  ASSERT_EQ(poly.sizes(), torch::IntArrayRef({1, 8, 4, 2}));
  // All 8 orderings of a 4-gon are distinct cyclic shifts / reversals.
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b) EXPECT_FALSE(torch::equal(poly[0][a], poly[0][b])) << a << b;
  auto rev = pts[0].flip(0);
  bool found_rev = false;
  for (int a = 0; a < 8; ++a) found_rev |= torch::equal(poly[0][a], rev);
  EXPECT_TRUE(found_rev);
  auto polyline = equivalentOrderings(pts, torch::tensor({false}));
  EXPECT_TRUE(torch::equal(polyline[0][0], pts[0]));
  EXPECT_TRUE(torch::equal(polyline[0][1], rev));
}

TEST(InvDriverLosses, MapMatchingLossIsZeroOnPermutedGroundTruth) {
  const InvDriverConfig c = smallConfig();
  const BevRange range = BevRange::of(c);
  SampleTargets t;
  t.map_labels = torch::tensor({0, 1, 2}, torch::kLong);
  auto divider = line(-20, 3, 25, 4), crossing = rectangle(8, -4), boundary = line(-28, -7, 28, -6);
  t.map_points = torch::stack({divider, crossing, boundary});
  t.map_closed = torch::tensor({false, true, false});
  // Predictions: 10 queries; the divider reversed at query 7, the crossing started at its 6th
  // point and walked backwards at query 2, the boundary as is at query 4.
  torch::manual_seed(0);
  auto pts = torch::rand({1, 10, kP, 2});
  auto logits = torch::full({1, 10, 3}, -20.0);
  pts[0][7] = range.normalize(divider.flip(0));
  auto shifted = torch::roll(crossing, -5, 0).flip(0);
  pts[0][2] = range.normalize(shifted);
  pts[0][4] = range.normalize(boundary);
  logits[0][7][0] = 20;
  logits[0][2][1] = 20;
  logits[0][4][2] = 20;
  auto terms = mapLosses(pts, logits, {t}, c);
  EXPECT_LT(terms["map_cls"].item<double>(), 1e-6);
  EXPECT_LT(terms["map_pts"].item<double>(), 1e-6);
  EXPECT_LT(terms["map_dir"].item<double>(), 1e-6);
  // Moving the crossing's prediction makes the point loss positive.
  pts[0][2] = pts[0][2] + 0.01;
  EXPECT_GT(mapLosses(pts, logits, {t}, c)["map_pts"].item<double>(), 0.1);
}

TEST(InvDriverLosses, AgentMatchingAndMotionLossesAreZeroOnPermutedGroundTruth) {
  const InvDriverConfig c = smallConfig();
  SampleTargets t;
  t.agent_labels = torch::tensor({0, 5}, torch::kLong);
  t.agent_boxes = torch::tensor({{10.0, 2.0, 4.5, 1.9, 0.1}, {-5.0, -3.0, 0.6, 0.6, 1.5}});
  t.agent_velocity = torch::tensor({{5.0, 0.2}, {0.0, 1.0}});
  t.agent_future = torch::cumsum(torch::randn({2, 6, 2}), 1);
  t.agent_future_valid = torch::ones({2, 6}, torch::kBool);
  t.agent_future_valid[1][5] = false;
  const int64_t a = 8, modes = c.motion_modes;
  auto logits = torch::full({1, a, 6}, -20.0);
  auto boxes = torch::randn({1, a, 8}) * 10;
  auto motion = torch::randn({1, a, modes, 6, 2}) * 5;
  auto mlogits = torch::full({1, a, modes}, -20.0);
  auto code = encodeBoxes(t.agent_boxes, t.agent_velocity);
  boxes[0][6] = code[0];
  boxes[0][1] = code[1];
  logits[0][6][0] = 20;
  logits[0][1][5] = 20;
  motion[0][6][3] = t.agent_future[0];
  mlogits[0][6][3] = 20;
  motion[0][1][0] = t.agent_future[1];
  motion[0][1][0][5] += 100;  // an invalid step does not count
  mlogits[0][1][0] = 20;
  auto terms = agentLosses(logits, boxes, motion, mlogits, {t}, c);
  for (const char* k : {"det_cls", "det_box", "motion_reg", "motion_cls"})
    EXPECT_LT(terms[k].item<double>(), 1e-5) << k;
}

torch::Tensor straightPlan(double step = 2.5) {
  return (torch::arange(1, 7, torch::kFloat) * step).unsqueeze(1) *
         torch::tensor({1.0f, 0.0f}).unsqueeze(0);
}

TEST(InvDriverLosses, EndToEndOnModelOutputs) {
  torch::set_num_threads(1);
  const InvDriverConfig c = smallConfig();
  torch::manual_seed(5);
  InvDriverModel model(c);
  auto out = model(randomInput(c, 2));
  std::vector<SampleTargets> targets(2);
  for (auto& t : targets) {
    t.map_labels = torch::tensor({0, 2, 1}, torch::kLong);
    t.map_points = torch::stack({line(-10, 2, 20, 2), line(-20, -5, 25, -5), rectangle(10, 0)});
    t.map_closed = torch::tensor({false, false, true});
    t.agent_labels = torch::tensor({0}, torch::kLong);
    t.agent_boxes = torch::tensor({{8.0, 0.5, 4.5, 1.9, 0.0}});
    t.agent_velocity = torch::tensor({{3.0, 0.0}});
    t.agent_future = torch::cumsum(torch::full({1, 6, 2}, 1.0), 1);
    t.agent_future_valid = torch::ones({1, 6}, torch::kBool);
    t.ego_future = straightPlan();
    t.ego_future_valid = torch::ones({6}, torch::kBool);
  }
  targets[1].agent_labels = torch::zeros({0}, torch::kLong);  // a sample without agents
  targets[1].agent_boxes = torch::zeros({0, 5});
  targets[1].agent_velocity = torch::zeros({0, 2});
  targets[1].agent_future = torch::zeros({0, 6, 2});
  targets[1].agent_future_valid = torch::zeros({0, 6}, torch::kBool);
  auto terms = computeLosses(out, targets, c, true);
  for (const char* k : {"map_cls", "map_pts", "map_dir", "det_cls", "det_box", "motion_reg",
                        "motion_cls", "plan_l1", "plan_collision", "plan_boundary",
                        "plan_direction", "aux_map", "aux_det", "total"}) {
    ASSERT_TRUE(terms.count(k)) << k;
    EXPECT_TRUE(std::isfinite(terms[k].item<double>())) << k;
  }
  EXPECT_GT(terms["plan_l1"].item<double>(), 0.0);
  terms["total"].backward();
  int64_t with_grad = 0;
  for (const auto& p : model->parameters())
    if (p.grad().defined() && p.grad().abs().sum().item<double>() > 0) ++with_grad;
  EXPECT_GT(with_grad, int64_t(model->parameters().size() / 2));
  auto perception = computeLosses(model(randomInput(c, 2)), targets, c, false);
  EXPECT_EQ(perception.count("plan_collision"), 0u);
  EXPECT_EQ(perception.count("plan_l1"), 1u);
  InvDriverConfig no_aux = c;
  no_aux.loss.aux_layers = false;
  EXPECT_EQ(computeLosses(model(randomInput(c, 2)), targets, no_aux, true).count("aux_map"), 0u);
}

TEST(InvDriverLosses, ConstraintsActOnTheGroundTruthOfAHandMadeCollidingSample) {
  torch::set_num_threads(1);
  InvDriverConfig c = smallConfig();
  c.loss.aux_layers = false;
  torch::manual_seed(6);
  InvDriverModel model(c);
  ModelOutput out = model(randomInput(c, 1));
  // Every mode drives straight on, through a car parked 8 m ahead and along a boundary 0.5 m to
  // its left.
  out.plan = straightPlan().view({1, 1, 6, 2}).expand_as(out.plan).clone().requires_grad_(true);
  SampleTargets t;
  t.map_labels = torch::tensor({2}, torch::kLong);
  t.map_points = line(-10, 0.5, 30, 0.5).unsqueeze(0);
  t.map_closed = torch::tensor({false});
  t.agent_labels = torch::tensor({0}, torch::kLong);
  t.agent_boxes = torch::tensor({{8.0, 0.0, 4.5, 1.9, 0.0}});
  t.agent_velocity = torch::zeros({1, 2});
  t.agent_future = torch::zeros({1, 6, 2});  // it stays where it is
  t.agent_future_valid = torch::ones({1, 6}, torch::kBool);
  t.ego_future = straightPlan();
  t.ego_future_valid = torch::ones({6}, torch::kBool);
  auto gt = computeLosses(out, {t}, c, true);
  EXPECT_GT(gt["plan_collision"].item<double>(), 0.0);
  EXPECT_GT(gt["plan_boundary"].item<double>(), 0.0);
  gt["plan_collision"].backward();
  EXPECT_GT(out.plan.grad().abs().sum().item<double>(), 0.0);  // it moves the plan
  // The clearance term is there only with its weight set.
  EXPECT_EQ(gt.count("plan_clearance"), 0u);
  InvDriverConfig clearance = c;
  clearance.loss.plan_clearance = 1.0;
  EXPECT_GT(computeLosses(out, {t}, clearance, true).at("plan_clearance").item<double>(), 0.0);
  // The same sample read through an untrained model's detections (pred, VAD's choice): no agent
  // or boundary reaches the score threshold, so the constraints do nothing.
  c.loss.constraint_targets = "pred";
  c.loss.score_threshold = 1.01;  // nothing passes, whatever the random init scores
  auto pred = computeLosses(out, {t}, c, true);
  EXPECT_EQ(pred["plan_collision"].item<double>(), 0.0);
  EXPECT_EQ(pred["plan_boundary"].item<double>(), 0.0);
  // A car beside the lane, 6 m to the right, costs nothing.
  c.loss.constraint_targets = "gt";
  t.agent_boxes = torch::tensor({{8.0, -6.0, 4.5, 1.9, 0.0}});
  EXPECT_EQ(computeLosses(out, {t}, c, true)["plan_collision"].item<double>(), 0.0);
}

}  // namespace
}  // namespace invd
