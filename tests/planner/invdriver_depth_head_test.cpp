// The depth head and the depth-weighted lift: bins, the head's uniform start, the factor a depth
// distribution gives each pillar point, the lift's dependence on depth alone, and the loss.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/losses.h"

namespace invd {
namespace {

InvDriverConfig depthConfig(bool lift) {
  InvDriverConfig c = cpuProfile();
  c.depth_bins = 40;  // 1 m bins over [1, 41] m
  c.depth_lift = lift;
  c.loss.depth = 1.0;
  return c;
}

TEST(DepthHead, BinsCoverTheRangeAndTheLastHoldsFartherSurfacesAndTheSky) {
  const InvDriverConfig c = depthConfig(true);
  auto bins = depthBin(torch::tensor({0.5, 1.5, 2.0, 10.2, 40.9, 100.0, 0.0}), c);
  EXPECT_EQ(bins[0].item<int64_t>(), 0);
  EXPECT_EQ(bins[1].item<int64_t>(), 0);
  EXPECT_EQ(bins[2].item<int64_t>(), 1);
  EXPECT_EQ(bins[3].item<int64_t>(), 9);
  EXPECT_EQ(bins[4].item<int64_t>(), 39);
  EXPECT_EQ(bins[5].item<int64_t>(), 39);
  EXPECT_EQ(bins[6].item<int64_t>(), 39);  // sky
  // A confident distribution's expected depth is its bin's centre.
  auto logits = torch::full({1, 40, 1, 1}, -30.0);
  logits[0][9][0][0] = 30.0;
  EXPECT_NEAR(expectedDepth(logits, c).item<double>(), 10.5, 1e-4);
}

TEST(DepthHead, TheModelPredictsDepthOnTheStride8GridAndStartsUniform) {
  torch::manual_seed(0);
  const InvDriverConfig c = depthConfig(true);
  InvDriverModel model(c);
  torch::NoGradGuard no_grad;
  auto out = model(randomInput(c, 2));
  ASSERT_TRUE(out.depth_logits.defined());
  EXPECT_EQ(out.depth_logits.sizes().vec(), (std::vector<int64_t>{2, 6, 40, 13, 22}));
  EXPECT_EQ(out.depth_logits.abs().max().item<double>(), 0.0);  // uniform: lifts as without
}

TEST(DepthHead, AUniformDepthLeavesTheLiftAsItWasWithoutDepth) {
  torch::manual_seed(3);
  BevEncoder with(depthConfig(true));
  auto in = randomInput(depthConfig(true), 1);
  auto feats = torch::randn({1, 6, 64, 7, 11});
  auto uniform = torch::full({6, 40, 13, 22}, 1.0 / 40);
  torch::NoGradGuard no_grad;
  auto a = with(feats, in.intrinsics, in.extrinsics, uniform);
  auto b = with(feats, in.intrinsics, in.extrinsics);
  EXPECT_LT((a - b).abs().max().item<double>(), 1e-4);
}

// Every bin's probability 1 at one depth in every cell of every camera.
torch::Tensor peakedAt(double metres, const InvDriverConfig& c) {
  auto probs = torch::zeros({6, c.depth_bins, 13, 22});
  probs.select(1, depthBin(torch::tensor(metres), c).item<int64_t>()).fill_(1.0);
  return probs;
}

TEST(DepthHead, APeakedDepthWeightsThePillarPointsAtThatDepthAndNoOthers) {
  const InvDriverConfig c = depthConfig(true);
  BevEncoder bev(c);
  auto in = randomInput(c, 1);
  auto factor = bev->depthFactors(peakedAt(10.5, c), in.intrinsics, in.extrinsics);  // bin 9
  const auto p = bev->projectPillars(in.intrinsics, in.extrinsics);
  auto depth = p.depth.view({1, 6, -1, 5}).permute({0, 2, 1, 3});  // (B, N, C, Z) like factor
  auto valid = p.valid.view({1, 6, -1, 5}).permute({0, 2, 1, 3});
  auto near_centre = valid.logical_and((depth - 10.5).abs() < 0.25);
  auto far_off = valid.logical_and((depth - 10.5).abs() > 1.01);
  ASSERT_GT(near_centre.sum().item<int64_t>(), 10);
  ASSERT_GT(far_off.sum().item<int64_t>(), 1000);
  EXPECT_GT(factor.masked_select(near_centre).min().item<double>(), 0.75 * 40);
  EXPECT_EQ(factor.masked_select(far_off).max().item<double>(), 0.0);
  EXPECT_EQ(factor.masked_select(valid.logical_not()).abs().max().item<double>(), 0.0);
}

TEST(DepthHead, TheLiftChangesWhenOnlyThePredictedDepthChanges) {
  torch::manual_seed(1);
  const InvDriverConfig c = depthConfig(true);
  BevEncoder bev(c);
  auto in = randomInput(c, 1);
  auto feats = torch::randn({1, 6, 64, 7, 11});
  torch::NoGradGuard no_grad;
  auto near = bev(feats, in.intrinsics, in.extrinsics, peakedAt(8.0, c));
  auto far = bev(feats, in.intrinsics, in.extrinsics, peakedAt(20.0, c));
  auto again = bev(feats, in.intrinsics, in.extrinsics, peakedAt(8.0, c));
  EXPECT_EQ((near - again).abs().max().item<double>(), 0.0);
  EXPECT_GT((near - far).abs().mean().item<double>(), 1e-2);
}

TEST(DepthHead, TheLossTrainsTheHeadTowardsTheTargetBins) {
  torch::manual_seed(2);
  const InvDriverConfig c = depthConfig(true);
  InvDriverModel model(c);
  auto out = model(randomInput(c, 1));
  SampleTargets t;
  t.depth = torch::full({6, 13, 22}, 12.3);  // bin 11 everywhere
  auto loss = depthLoss(out, {t}, c);
  EXPECT_NEAR(loss.item<double>(), std::log(40.0), 1e-4);  // uniform start
  loss.backward();
  auto& bias = model->depth_head->body->ptr<torch::nn::Conv2dImpl>(3)->bias;
  ASSERT_TRUE(bias.grad().defined());
  EXPECT_LT(bias.grad()[11].item<double>(), 0);  // raising bin 11 lowers the loss
  EXPECT_GT(bias.grad()[0].item<double>(), 0);
}

TEST(DepthHead, ConfigRefusesADepthLiftWithoutAHead) {
  InvDriverConfig c = cpuProfile();
  c.depth_lift = true;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = depthConfig(true);
  c.depth_max = 0.5;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = depthConfig(true);
  EXPECT_NO_THROW(validate(c));
  EXPECT_EQ(fromJson(toJson(c)).depth_bins, 40);
  EXPECT_FALSE(architectureMismatches(cpuProfile(), c).empty());  // the head's parameters
}

}  // namespace
}  // namespace invd
