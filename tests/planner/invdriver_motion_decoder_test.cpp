// The motion decoder keeps instances apart: with masked intra-instance attention one (agent,
// mode) trajectory's queries, or one agent's features, never change another's outputs; with
// the unmasked ablation they do.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "invdriver_synthetic.h"
#include "planner/invdriver/model/motion_decoder.h"

namespace invd {
namespace {

InvDriverConfig config(AttentionMode mode) {
  InvDriverConfig c = synthetic::tinyConfig();
  c.motion_layers = 2;
  c.attention_mode = mode;
  return c;
}

double maxDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

// One layer on A * M instances of P point queries: instance 3's queries (and positions) are
// changed; returns the largest change of instance 0's outputs and of instance 3's.
std::pair<double, double> layerEffect(AttentionMode mode) {
  const InvDriverConfig c = config(mode);
  torch::manual_seed(5);
  MotionDecoderLayer layer(c);
  layer->eval();
  torch::NoGradGuard no_grad;
  const int64_t p = c.motion_points, g = 4 * c.motion_modes, d = c.embed_dim;
  auto x = torch::randn({1, g * p, d}), pos = torch::randn({1, g * p, d});
  auto map = torch::randn({1, 10, d}), map_pos = torch::randn({1, 10, d});
  auto x2 = x.clone(), pos2 = pos.clone();
  x2.slice(1, 3 * p, 4 * p) += 3 * torch::randn({1, p, d});
  pos2.slice(1, 3 * p, 4 * p) += torch::randn({1, p, d});
  const auto a = layer(x, pos, map, map_pos), b = layer(x2, pos2, map, map_pos);
  return {maxDiff(a.slice(1, 0, p), b.slice(1, 0, p)),
          maxDiff(a.slice(1, 3 * p, 4 * p), b.slice(1, 3 * p, 4 * p))};
}

TEST(MotionDecoder, LayerKeepsInstancesApartUnderMasking) {
  const auto grouped = layerEffect(AttentionMode::grouped);
  EXPECT_EQ(grouped.first, 0.0);
  EXPECT_GT(grouped.second, 1e-3);  // the changed instance itself moves
  const auto dense = layerEffect(AttentionMode::dense_masked);
  EXPECT_LT(dense.first, 1e-6);
  EXPECT_GT(dense.second, 1e-3);
  EXPECT_GT(layerEffect(AttentionMode::full).first, 1e-4);  // unmasked: instances interact
}

TEST(MotionDecoder, OneAgentsFeaturesNeverReachAnotherAgent) {
  const InvDriverConfig c = config(AttentionMode::grouped);
  torch::manual_seed(6);
  MotionDecoder decoder(c);
  decoder->eval();
  torch::NoGradGuard no_grad;
  const int64_t na = 5, d = c.embed_dim;
  auto agents = torch::randn({1, na, d}), centres = torch::rand({1, na, 2});
  auto map = torch::randn({1, 10, d}), map_centres = torch::rand({1, 10, 2});
  auto agents2 = agents.clone();
  agents2[0][2] += 2 * torch::randn({d});  // agent 2 only
  auto run = [&](const torch::Tensor& f) { return decoder(f, centres, map, map_centres); };
  auto a = run(agents), b = run(agents2);
  for (int64_t k = 0; k < na; ++k) {
    const double traj = maxDiff(a.trajectories[0][k], b.trajectories[0][k]);
    const double logit = maxDiff(a.logits[0][k], b.logits[0][k]);
    if (k == 2) {
      EXPECT_GT(traj, 1e-4);
      EXPECT_GT(logit, 1e-5);
    } else {
      EXPECT_EQ(traj, 0.0) << "agent " << k;
      EXPECT_EQ(logit, 0.0) << "agent " << k;
    }
  }
  // The unmasked ablation lets agent 2 change the others.
  for (auto& m : decoder->modules())
    if (auto* ia = m->as<IntraAttention>()) ia->setMode(AttentionMode::full);
  a = run(agents);
  b = run(agents2);
  EXPECT_GT(maxDiff(a.trajectories[0][0], b.trajectories[0][0]), 1e-5);
}

}  // namespace
}  // namespace invd
