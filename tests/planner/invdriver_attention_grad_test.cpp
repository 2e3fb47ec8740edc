// Training attention without stored scores (fast/attention_grad.h): its outputs and gradients
// against LibTorch's softmax and matmul, with and without key masks, across block boundaries, and
// inside MultiHeadAttention's training forward; and the order of the sums in its products
// (small_gemm.h).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "planner/invdriver/fast/attention_grad.h"
#include "planner/invdriver/fast/per_isa.h"
#include "planner/invdriver/fast/small_gemm.h"
#include "planner/invdriver/model/intra_attention.h"

namespace invd {
namespace {

double maxDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

struct Grads {
  torch::Tensor out, dq, dk, dv;
};

Grads run(bool own, const torch::Tensor& q0, const torch::Tensor& k0, const torch::Tensor& v0,
          const torch::Tensor& mask, const torch::Tensor& w) {
  auto q = q0.clone().requires_grad_(), k = k0.clone().requires_grad_(),
       v = v0.clone().requires_grad_();
  torch::Tensor out;
  if (own) {
    out = attentionWithGradients(q, k, v, mask);
  } else {
    auto scores = torch::matmul(q, k.transpose(1, 2));
    if (mask.defined())
      scores = scores + mask.repeat_interleave(q.size(0) / mask.size(0), 0).unsqueeze(1);
    out = torch::matmul(torch::softmax(scores, -1), v);
  }
  (out * w).sum().backward();
  return {out.detach(), q.grad(), k.grad(), v.grad()};
}

TEST(AttentionWithGradients, AgreesWithTorchsSoftmaxAndMatmul) {
  torch::manual_seed(4);
  // (matrices, queries, keys, head width, mask rows): the map decoder's inter-instance attention,
  // a masked cross-attention whose queries cross a 32-row block, one key, a fully masked row, and
  // key sets longer than one pass of the products (the unmasked ablation's), masked and not.
  for (const auto& [g, lq, lk, dh, m] : {std::tuple{12, 100, 100, 8, 0},
                                         {6, 33, 50, 16, 3},
                                         {4, 5, 1, 8, 0},
                                         {8, 40, 20, 8, 2},
                                         {4, 300, 300, 16, 0},
                                         {2, 45, 517, 16, 1}}) {
    const auto q = torch::randn({g, lq, dh}), k = torch::randn({g, lk, dh}),
               v = torch::randn({g, lk, dh}), w = torch::randn({g, lq, dh});
    torch::Tensor mask;
    if (m > 0) {
      mask = torch::where(torch::rand({m, lk}) < 0.4, torch::full({m, lk}, -1e9),
                          torch::zeros({m, lk}));
      if (lk == 20) mask[1].fill_(-1e9);  // an empty scene: uniform, as LibTorch's
    }
    ASSERT_TRUE(usesAttentionWithGradients(q, k, v, mask));
    const Grads a = run(true, q, k, v, mask, w), b = run(false, q, k, v, mask, w);
    const std::string what = std::to_string(g) + "x" + std::to_string(lq) + "x" +
                             std::to_string(lk) + "x" + std::to_string(dh);
    EXPECT_LT(maxDiff(a.out, b.out), 1e-5) << what;
    EXPECT_LT(maxDiff(a.dq, b.dq), 1e-4) << what;
    EXPECT_LT(maxDiff(a.dk, b.dk), 1e-4) << what;
    EXPECT_LT(maxDiff(a.dv, b.dv), 1e-4) << what;
  }
}

// Every output of gemmRowMajor is its k products summed in order, one multiply-add at a time
// (fused where the instruction set has FMA), across passes of 128 and short blocks: what keeps
// trained weights bit for bit when the kernel's blocking changes.
TEST(SmallGemm, SumsEachOutputsProductsInOrder) {
  const bool fused = kernelIsaLevel() >= 3;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  for (const auto& [m, k, n] : {std::tuple{1, 1, 1},
                                {4, 16, 16},
                                {7, 5, 3},
                                {33, 300, 17},
                                {5, 129, 50},
                                {32, 32, 600},
                                {20, 20, 32}}) {
    std::vector<float> a(m * k), b(k * n), c(m * n, std::nanf(""));
    for (float& x : a) x = uniform(rng);
    for (float& x : b) x = uniform(rng);
    gemmRowMajor(a.data(), b.data(), c.data(), m, k, n);
    int differ = 0;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) {
        float sum = 0.0f;
        for (int p = 0; p < k; ++p) {
          const float x = a[i * k + p], y = b[p * n + j];
          sum = fused ? std::fma(x, y, sum) : sum + x * y;
        }
        differ += !(sum == c[i * n + j]);
      }
    EXPECT_EQ(differ, 0) << m << "x" << k << "x" << n << " on " << kernelIsa();
  }
}

TEST(AttentionWithGradients, RefusesWhatItDoesNotTake) {
  const auto q = torch::randn({4, 10, 8}), k = torch::randn({4, kAttentionMaxKeys + 1, 8});
  EXPECT_FALSE(usesAttentionWithGradients(q, k, k));  // more keys than its scratch holds
  EXPECT_TRUE(usesAttentionWithGradients(q, k.narrow(1, 0, kAttentionMaxKeys),
                                         k.narrow(1, 0, kAttentionMaxKeys)));
  const auto k2 = torch::randn({4, 20, 8});
  EXPECT_FALSE(usesAttentionWithGradients(q, k2, k2, torch::zeros({3, 20})));  // 3 rows, 4 matrices
  EXPECT_FALSE(usesAttentionWithGradients(q.to(torch::kDouble), k2, k2));
  EXPECT_THROW(attentionWithGradients(q, k, k), c10::Error);
}

// MultiHeadAttention in training: its own path (a key mask of the ground-truth kind) gives the
// outputs and parameter gradients of LibTorch's.
TEST(AttentionWithGradients, MultiHeadAttentionTrainsAsWithLibTorchsKernels) {
  torch::manual_seed(5);
  MultiHeadAttention attn(32, 4, 0.0);
  attn->train();
  const auto x = torch::randn({3, 60, 32}), y = torch::randn({3, 45, 32});
  auto mask = torch::zeros({3, 1, 1, 45});
  mask.narrow(3, 30, 15).fill_(-1e9);
  const auto w = torch::randn({3, 60, 32});
  auto grads = [&](bool fast) {
    attn->setFastKernels(fast);
    attn->zero_grad();
    auto out = attn(x, y, y, mask);
    (out * w).sum().backward();
    std::vector<torch::Tensor> g{out.detach()};
    for (const auto& p : attn->parameters()) g.push_back(p.grad().clone());
    return g;
  };
  const auto own = grads(true), reference = grads(false);
  ASSERT_EQ(own.size(), reference.size());
  for (size_t i = 0; i < own.size(); ++i) EXPECT_LT(maxDiff(own[i], reference[i]), 1e-4) << i;
}

}  // namespace
}  // namespace invd
