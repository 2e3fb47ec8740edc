// Intra-instance attention: grouped equals dense_masked (forward and backward), full differs, and
// masked modes never let one instance see another.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "planner/invdriver/model/intra_attention.h"

namespace invd {
namespace {

constexpr int64_t kB = 2, kG = 7, kP = 5, kD = 32, kH = 4;

IntraAttention make(AttentionMode mode) {
  torch::manual_seed(3);
  IntraAttentionOptions o;
  o.dim = kD;
  o.heads = kH;
  o.mode = mode;
  return IntraAttention(o);
}

double maxDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

struct Run {
  torch::Tensor out, grad_x, grad_pos;
  std::vector<torch::Tensor> grad_params;
};

Run run(IntraAttention& m, const torch::Tensor& x0, const torch::Tensor& pos0,
        const torch::Tensor& w) {
  m->zero_grad();
  auto x = x0.clone().requires_grad_(true);
  auto pos = pos0.clone().requires_grad_(true);
  auto out = m(x, kP, pos);
  (out * w).sum().backward();
  Run r{out.detach(), x.grad().clone(), pos.grad().clone(), {}};
  for (auto& p : m->parameters()) r.grad_params.push_back(p.grad().clone());
  return r;
}

TEST(IntraAttention, GroupedEqualsDenseMaskedForwardAndBackward) {
  torch::set_num_threads(1);
  auto grouped = make(AttentionMode::grouped);
  auto dense = make(AttentionMode::dense_masked);
  // Same parameters (same seed), and check it.
  auto pg = grouped->parameters(), pd = dense->parameters();
  ASSERT_EQ(pg.size(), pd.size());
  for (size_t i = 0; i < pg.size(); ++i) ASSERT_TRUE(torch::equal(pg[i], pd[i]));

  torch::manual_seed(11);
  auto x = torch::randn({kB, kG * kP, kD});
  auto pos = torch::randn({kB, kG * kP, kD});
  auto w = torch::randn({kB, kG * kP, kD});
  auto a = run(grouped, x, pos, w), b = run(dense, x, pos, w);
  EXPECT_LT(maxDiff(a.out, b.out), 1e-5);
  EXPECT_LT(maxDiff(a.grad_x, b.grad_x), 1e-5);
  EXPECT_LT(maxDiff(a.grad_pos, b.grad_pos), 1e-5);
  ASSERT_EQ(a.grad_params.size(), b.grad_params.size());
  for (size_t i = 0; i < a.grad_params.size(); ++i)
    EXPECT_LT(maxDiff(a.grad_params[i], b.grad_params[i]), 1e-5) << "parameter " << i;
  // The gradients are not trivially zero.
  EXPECT_GT(a.grad_params[0].abs().sum().item<double>(), 0);
}

TEST(IntraAttention, FullDiffersFromMasked) {
  auto grouped = make(AttentionMode::grouped);
  auto full = make(AttentionMode::full);
  torch::manual_seed(12);
  auto x = torch::randn({kB, kG * kP, kD});
  EXPECT_GT(maxDiff(grouped(x, kP), full(x, kP)), 1e-3);
}

TEST(IntraAttention, SetModeSwitchesTheSameModule) {
  auto m = make(AttentionMode::grouped);
  torch::manual_seed(13);
  auto x = torch::randn({1, kG * kP, kD});
  auto a = m(x, kP);
  m->setMode(AttentionMode::dense_masked);
  EXPECT_LT(maxDiff(a, m(x, kP)), 1e-5);
  m->setMode(AttentionMode::full);
  EXPECT_GT(maxDiff(a, m(x, kP)), 1e-3);
}

// Changing instance 3's inputs must not move instance 0's outputs under masking.
double otherInstanceEffect(AttentionMode mode) {
  auto m = make(mode);
  torch::manual_seed(14);
  auto x = torch::randn({1, kG * kP, kD});
  auto pos = torch::randn({1, kG * kP, kD});
  auto y = x.clone(), pos2 = pos.clone();
  y.slice(1, 3 * kP, 4 * kP) += torch::randn({1, kP, kD}) * 3;
  pos2.slice(1, 3 * kP, 4 * kP) += torch::randn({1, kP, kD});
  auto a = m(x, kP, pos).slice(1, 0, kP), b = m(y, kP, pos2).slice(1, 0, kP);
  return maxDiff(a, b);
}

TEST(IntraAttention, InstancesAreIsolatedUnderMasking) {
  EXPECT_EQ(otherInstanceEffect(AttentionMode::grouped), 0.0);
  EXPECT_LT(otherInstanceEffect(AttentionMode::dense_masked), 1e-6);
  EXPECT_GT(otherInstanceEffect(AttentionMode::full), 1e-3);
}

TEST(IntraAttention, BlockDiagonalMask) {
  auto m = blockDiagonalMask(3, 2);
  ASSERT_EQ(m.size(0), 6);
  EXPECT_EQ(m[0][1].item<float>(), 0.f);
  EXPECT_EQ(m[1][0].item<float>(), 0.f);
  EXPECT_TRUE(std::isinf(m[1][2].item<float>()));
  EXPECT_EQ(m[5][4].item<float>(), 0.f);
}

TEST(IntraAttention, RandomBlockingMatchesAcrossModesAndOnlyInTraining) {
  IntraAttentionOptions o;
  o.dim = kD;
  o.heads = kH;
  o.block_prob = 0.25;
  torch::manual_seed(3);
  IntraAttention grouped(o);
  o.mode = AttentionMode::dense_masked;
  torch::manual_seed(3);
  IntraAttention dense(o);
  torch::manual_seed(15);
  auto x = torch::randn({kB, kG * kP, kD});
  // Training: the same random draw in both modes gives the same result, and it differs from
  // the unblocked output.
  torch::manual_seed(99);
  auto a = grouped(x, kP);
  torch::manual_seed(99);
  auto b = dense(x, kP);
  EXPECT_LT(maxDiff(a, b), 1e-5);
  EXPECT_FALSE(torch::isnan(a).any().item<bool>());
  grouped->eval();
  auto c = grouped(x, kP);
  EXPECT_GT(maxDiff(a, c), 1e-4);
  // Evaluation: no blocking, deterministic.
  EXPECT_EQ(maxDiff(c, grouped(x, kP)), 0.0);
}

}  // namespace
}  // namespace invd

namespace invd {
namespace {

// forward() with LibTorch's kernels on the rows regrouped by residue (B*P, G, d), regrouped back:
// the plain definition.
torch::Tensor perResidueByCopies(MultiHeadAttention& mha, const torch::Tensor& qk,
                                 const torch::Tensor& v, int64_t p) {
  const int64_t b = qk.size(0), r = qk.size(1), d = qk.size(2), g = r / p;
  auto regroup = [&](const torch::Tensor& t) {
    return t.reshape({b, g, p, d}).transpose(1, 2).reshape({b * p, g, d});
  };
  mha->setFastKernels(false);  // LibTorch's kernels, no cached weights
  auto out = mha(regroup(qk), regroup(qk), regroup(v));
  mha->setFastKernels(true);
  return out.view({b, p, g, d}).transpose(1, 2).reshape({b, r, d});
}

TEST(MultiHeadAttention, PerResidueEqualsTheRegroupedRowsOnEveryPath) {
  torch::manual_seed(21);
  MultiHeadAttention mha(16, 4);
  mha->eval();
  const int64_t b = 2, g = 9, p = 5;
  const auto qk = torch::randn({b, g * p, 16}), v = torch::randn({b, g * p, 16});
  {
    torch::NoGradGuard no_grad;  // the fused path, without copies
    const auto want = perResidueByCopies(mha, qk, v, p);
    EXPECT_LT(maxDiff(mha->forwardPerResidue(qk, v, p), want), 1e-5);
    // Rows of another residue do not reach this one.
    auto other = v.clone();
    other.select(1, 1).add_(10.0);  // row 1: residue 1
    const auto changed = mha->forwardPerResidue(qk, other, p);
    const auto base = mha->forwardPerResidue(qk, v, p);
    for (int64_t row = 0; row < g * p; ++row) {
      const double diff = maxDiff(changed.select(1, row), base.select(1, row));
      if (row % p == 1)
        EXPECT_GT(diff, 1e-3) << row;
      else
        EXPECT_EQ(diff, 0.0) << row;
    }
    // The joint q/k weights follow a parameter change.
    mha->q_proj->weight.add_(0.3);
    EXPECT_LT(maxDiff(mha->forwardPerResidue(qk, v, p), perResidueByCopies(mha, qk, v, p)), 1e-5);
  }
  const auto with_grad = mha->forwardPerResidue(qk, v, p);  // LibTorch's path
  torch::NoGradGuard no_grad;
  EXPECT_LT(maxDiff(with_grad, perResidueByCopies(mha, qk, v, p)), 1e-5);
  EXPECT_THROW(mha->forwardPerResidue(qk.narrow(1, 0, 7), v.narrow(1, 0, 7), p), std::exception);
}

}  // namespace
}  // namespace invd
