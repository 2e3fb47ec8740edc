// The temporal BEV input: dead reckoning between ticks, the previous BEV moved into the current
// ego frame, the fusion that starts as the identity, a single-frame checkpoint loaded into a
// temporal model, and the previous keyframes of a shard's samples.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "invdriver_synthetic.h"
#include "planner/invdriver/model/ego_motion.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/previous_keyframe.h"

namespace invd {
namespace {
using namespace invd::synthetic;

TEST(EgoMotion, DeadReckoningIsExactOnAnArcAndAStraight) {
  const EgoMotion straight = deadReckoning({0.0, 10.0, 0.0}, {0.5, 12.0, 0.0});
  EXPECT_NEAR(straight.dx, 5.5, 1e-12);
  EXPECT_NEAR(straight.dy, 0.0, 1e-12);
  EXPECT_NEAR(straight.dyaw, 0.0, 1e-12);
  // 8 m/s at 0.4 rad/s for 0.5 s: a circle of radius 20 m, 0.2 rad of it.
  const EgoMotion arc = deadReckoning({1.0, 8.0, 0.4}, {1.5, 8.0, 0.4});
  EXPECT_NEAR(arc.dx, 20 * std::sin(0.2), 1e-9);
  EXPECT_NEAR(arc.dy, 20 * (1 - std::cos(0.2)), 1e-9);
  EXPECT_NEAR(arc.dyaw, 0.2, 1e-12);
}

TEST(EgoMotion, OnlyARecentEarlierTickIsAPredecessor) {
  EXPECT_TRUE(temporalPredecessor({1.0, 0, 0}, {1.5, 0, 0}));
  EXPECT_TRUE(temporalPredecessor({1.0, 0, 0}, {2.0, 0, 0}));
  EXPECT_FALSE(temporalPredecessor({1.0, 0, 0}, {2.5, 0, 0}));  // a gap
  EXPECT_FALSE(temporalPredecessor({1.0, 0, 0}, {1.0, 0, 0}));  // the same tick
  EXPECT_FALSE(temporalPredecessor({3.0, 0, 0}, {0.5, 0, 0}));  // a new rollout
}

// One marked cell of the default 50 x 25 grid (1.2 m cells): centre x = -29.4 + 1.2 col,
// y = -14.4 + 1.2 row.
torch::Tensor marked(const InvDriverConfig& c, int64_t row, int64_t col) {
  auto t = torch::zeros({1, 2, c.bev_size_y, c.bev_size_x});
  t[0][0][row][col] = 1.0;
  t[0][1][row][col] = -2.0;
  return t;
}

TEST(TemporalFusion, ThePreviousBevMovesWithTheEgo) {
  const InvDriverConfig c;
  const auto prev = marked(c, 12, 30);  // (6.6, 0) in the previous frame
  // 2.4 m forward: the mark is 2.4 m closer, two columns back.
  auto w = warpPreviousBev(prev, torch::tensor({{2.4, 0.0, 0.0}}), c);
  EXPECT_NEAR(w[0][0][12][28].item<double>(), 1.0, 1e-5);
  EXPECT_NEAR(w[0][1][12][28].item<double>(), -2.0, 1e-5);
  EXPECT_NEAR(w.abs().sum().item<double>(), 3.0, 1e-4);
  // 1.2 m to the left: the mark is one row lower.
  w = warpPreviousBev(prev, torch::tensor({{0.0, 1.2, 0.0}}), c);
  EXPECT_NEAR(w[0][0][11][30].item<double>(), 1.0, 1e-5);
  // Turned around in place: (6.6, 0) is now behind, at (-6.6, 0).
  w = warpPreviousBev(prev, torch::tensor({{0.0, 0.0, M_PI}}), c);
  EXPECT_NEAR(w[0][0][12][19].item<double>(), 1.0, 1e-4);
  // Driven past it by 40 m: nothing of the previous grid reaches the cell.
  w = warpPreviousBev(prev, torch::tensor({{40.0, 0.0, 0.0}}), c);
  EXPECT_EQ(w.abs().sum().item<double>(), 0.0);
}

TEST(TemporalFusion, StartsAsTheIdentityAndThenReadsOnlyValidPreviousFeatures) {
  InvDriverConfig c = tinyConfig();
  torch::manual_seed(1);
  TemporalFusion fusion(c);
  const auto cur = torch::randn({2, c.embed_dim, c.bev_size_y, c.bev_size_x});
  const auto prev = torch::randn_like(cur);
  const auto motion = torch::tensor({{1.0, 0.0, 0.0}, {0.5, 0.1, 0.05}});
  const auto valid = torch::tensor({1.0, 0.0});
  EXPECT_TRUE(torch::equal(fusion(cur, prev, motion, valid), cur));
  torch::NoGradGuard no_grad;
  fusion->out->weight.normal_(0, 0.1);
  const auto fused = fusion(cur, prev, motion, valid);
  const auto other = fusion(cur, prev * 2 + 1, motion, valid);
  EXPECT_GT((fused[0] - other[0]).abs().max().item<double>(), 1e-3);  // sample 0 reads prev
  EXPECT_TRUE(torch::equal(fused[1], other[1]));                      // sample 1 has none
  EXPECT_TRUE(torch::allclose(fusion(cur, torch::Tensor(), torch::Tensor(), torch::Tensor())[1],
                              fused[1], 1e-6, 1e-6));
}

TEST(TemporalFusion, ASingleFrameCheckpointStartsATemporalModelAsItself) {
  InvDriverConfig c = tinyConfig();
  torch::manual_seed(2);
  InvDriverModel single(c);
  const std::string path = std::string(INVD_BINARY_DIR) + "/invdriver_temporal_test.ckpt";
  saveCheckpoint(path, single);
  InvDriverConfig tc = c;
  tc.temporal_bev = true;
  EXPECT_FALSE(architectureMismatches(c, tc).empty());
  torch::manual_seed(3);
  InvDriverModel temporal(tc);
  const auto fresh = initFromCheckpoint(path, temporal);
  ASSERT_FALSE(fresh.empty());
  for (const auto& name : fresh) EXPECT_EQ(name.rfind("temporal_fusion.", 0), 0u) << name;
  single->eval();
  temporal->eval();
  torch::NoGradGuard no_grad;
  ModelInput in = randomInput(c, 2);
  const auto want = single(in).plan;
  const auto first = temporal(in);
  EXPECT_TRUE(torch::allclose(first.plan, want, 1e-5, 1e-5));
  in.bev_prev = first.bev;
  in.prev_motion = torch::tensor({{2.0, 0.0, 0.0}, {1.0, 0.0, 0.1}});
  in.prev_valid = torch::ones({2});
  EXPECT_TRUE(torch::allclose(temporal(in).plan, want, 1e-5, 1e-5));
  std::filesystem::remove(path);
}

TEST(PreviousKeyframes, TheSampleBeforeInTheShardWhenItWasTheLastTick) {
  Shard sh;
  for (int k = 0; k < 4; ++k) sh.samples.push_back(syntheticSample(k, 64, 36));
  sh.samples[3].time = 5.0;  // a gap after sample 2
  const std::vector<SampleRef> refs = {
      {&sh, &sh.samples[0]}, {&sh, &sh.samples[1]}, {&sh, &sh.samples[3]}, {&sh, &sh.samples[2]}};
  const PreviousKeyframes p = previousKeyframes(refs);
  EXPECT_EQ(p.found, (std::vector<bool>{false, true, false, true}));
  EXPECT_EQ(p.refs[1].second, &sh.samples[0]);
  EXPECT_EQ(p.refs[3].second, &sh.samples[1]);
  EXPECT_EQ(p.refs[0].second, &sh.samples[0]);  // none: the sample itself, not read
  EXPECT_TRUE(torch::equal(p.valid, torch::tensor({0.0f, 1.0f, 0.0f, 1.0f})));
  const EgoMotion m =
      deadReckoning({sh.samples[1].time, sh.samples[1].speed, sh.samples[1].yaw_rate},
                    {sh.samples[2].time, sh.samples[2].speed, sh.samples[2].yaw_rate});
  EXPECT_NEAR(p.motion[3][0].item<double>(), m.dx, 1e-5);
  EXPECT_NEAR(p.motion[3][2].item<double>(), m.dyaw, 1e-6);
  EXPECT_EQ(p.motion[0].abs().sum().item<double>(), 0.0);
}

TEST(PreviousKeyframes, TheComputedPreviousBevIsTheTrunkOnThePredecessorsImages) {
  torch::set_num_threads(1);
  Shard sh;
  sh.rig = syntheticRig(64, 36);
  for (int k = 0; k < 3; ++k) sh.samples.push_back(syntheticSample(k, 64, 36));
  InvDriverConfig c = tinyConfig();
  c.temporal_bev = true;
  torch::manual_seed(4);
  InvDriverModel model(c);
  model->eval();
  const PreviousKeyframes p = previousKeyframes({{&sh, &sh.samples[2]}, {&sh, &sh.samples[1]}});
  ModelInput in;
  addComputedPreviousBev(model, p, &in);
  torch::NoGradGuard no_grad;
  const auto want =
      model->trunkBev(makeBatch({{&sh, &sh.samples[1]}, {&sh, &sh.samples[0]}}, c).input);
  ASSERT_EQ(in.bev_prev.sizes(), want.sizes());
  EXPECT_TRUE(torch::allclose(in.bev_prev, want, 1e-5, 1e-5));
  EXPECT_FALSE(torch::allclose(in.bev_prev[0], in.bev_prev[1], 1e-3, 1e-3));  // one per sample
  EXPECT_TRUE(torch::equal(in.prev_valid, p.valid));
}

}  // namespace
}  // namespace invd
