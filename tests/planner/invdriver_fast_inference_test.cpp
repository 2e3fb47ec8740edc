// The planner's fast inference path: the batched small product, the fused attention, the cached
// constant map queries and the reference-kernel switch give LibTorch's own results; the profiler
// names every stage.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <tuple>

#include "planner/invdriver/fast/fast_kernels.h"
#include "planner/invdriver/fast/fast_sampling.h"
#include "planner/invdriver/fast/per_isa.h"
#include "planner/invdriver/fast/small_gemm.h"
#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/profile.h"
#include "planner/invdriver/runtime.h"

namespace invd {
namespace {

double maxDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

TEST(SmallMatmul, MatchesTorchMatmulOnManySmallMatrices) {
  torch::manual_seed(1);
  torch::NoGradGuard no_grad;
  const auto a = torch::randn({400, 20, 16}), b = torch::randn({400, 16, 20});
  ASSERT_TRUE(usesSmallMatmul(a, b));
  EXPECT_LT(maxDiff(batchedMatmul(a, b), torch::matmul(a, b)), 1e-5);
  // Four dimensions and a transposed (non-contiguous) operand, as in the attention.
  const auto q = torch::randn({2, 4, 20, 16}), k = torch::randn({2, 4, 20, 16});
  const auto kt = k.transpose(-2, -1);
  ASSERT_TRUE(usesSmallMatmul(q, kt));
  EXPECT_LT(maxDiff(batchedMatmul(q, kt), torch::matmul(q, kt)), 1e-5);
  EXPECT_EQ(batchedMatmul(q, kt).sizes(), torch::IntArrayRef({2, 4, 20, 20}));
  // The attention's value products (100 instances or 20 points, head width 16), the intra
  // scores, and sizes that are no multiple of the 4 x 16 register block.
  for (const auto& [m, k, n] :
       {std::tuple{100, 100, 16}, {20, 16, 20}, {7, 5, 19}, {4, 1, 32}, {9, 128, 17}, {1, 3, 1}}) {
    const auto x = torch::randn({80, m, k}), y = torch::randn({80, k, n});
    ASSERT_TRUE(usesSmallMatmul(x, y)) << m << "x" << k << "x" << n;
    EXPECT_LT(maxDiff(batchedMatmul(x, y), torch::matmul(x, y)), 1e-4) << m << "x" << k << "x" << n;
  }
}

TEST(SmallMatmul, LeavesEverythingElseToTorch) {
  torch::manual_seed(2);
  const auto a = torch::randn({400, 20, 16}), b = torch::randn({400, 16, 20});
  const auto w = torch::randn({400, 16, 20}, torch::requires_grad());
  EXPECT_FALSE(usesSmallMatmul(a, w)) << "autograd needs torch's kernel";
  EXPECT_FALSE(usesSmallMatmul(a.to(torch::kDouble), b.to(torch::kDouble)));
  EXPECT_FALSE(usesSmallMatmul(a.narrow(0, 0, 4), b.narrow(0, 0, 4))) << "few matrices";
  EXPECT_FALSE(usesSmallMatmul(torch::randn({8, 128, 128}), torch::randn({8, 128, 128})));
  EXPECT_FALSE(usesSmallMatmul(a, b.narrow(0, 0, 200))) << "different batch";
  EXPECT_FALSE(usesSmallMatmul(torch::randn({80, 20, 200}), torch::randn({80, 200, 16})))
      << "a long inner dimension";
  EXPECT_FALSE(usesSmallMatmul(torch::randn({80, 100, 16}), torch::randn({80, 16, 100})))
      << "a wide output";
  auto y = batchedMatmul(a, w);
  y.sum().backward();
  EXPECT_TRUE(w.grad().defined());
}

// In training the grouped attention's products and their gradients take the own loop too; the
// gradients agree with LibTorch's, where the shapes fit and where they do not.
TEST(SmallMatmul, GradientsAgreeWithTorchMatmul) {
  torch::manual_seed(3);
  for (const auto& [m, k, n] : {std::tuple{20, 16, 20}, {20, 20, 16}, {100, 16, 100}}) {
    const auto a0 = torch::randn({4, 6, m, k}), b0 = torch::randn({4, 6, k, n});
    const auto w = torch::randn({4, 6, m, n});
    auto grads = [&](bool own) {
      auto a = a0.clone().requires_grad_(), b = b0.clone().requires_grad_();
      auto y = own ? batchedMatmul(a, b) : torch::matmul(a, b);
      (y * w).sum().backward();
      return std::tuple{y.detach(), a.grad(), b.grad()};
    };
    const auto [y1, ga1, gb1] = grads(true);
    const auto [y2, ga2, gb2] = grads(false);
    EXPECT_LT(maxDiff(y1, y2), 1e-4) << m << "x" << k << "x" << n;
    EXPECT_LT(maxDiff(ga1, ga2), 1e-4) << m << "x" << k << "x" << n;
    EXPECT_LT(maxDiff(gb1, gb2), 1e-4) << m << "x" << k << "x" << n;
  }
}

TEST(SoftmaxLastDim, MatchesTorchSoftmaxAtEveryLength) {
  torch::manual_seed(6);
  torch::NoGradGuard no_grad;
  for (int64_t n : {1, 4, 6, 16, 20, 100}) {
    auto x = torch::randn({50, 3, n}) * 5;
    x.select(2, 0).fill_(-std::numeric_limits<float>::infinity());  // a masked entry
    if (n == 1) x.fill_(2.0f);
    const auto y = softmaxLastDim(x);
    EXPECT_LT(maxDiff(y, torch::softmax(x, -1)), 1e-6) << n;
    EXPECT_LT(maxDiff(y.sum(-1), torch::ones({50, 3})), 1e-5) << n;
  }
  const auto w = torch::randn({10, 100}, torch::requires_grad());
  torch::GradMode::set_enabled(true);
  softmaxLastDim(w).select(1, 3).sum().backward();
  EXPECT_TRUE(w.grad().defined()) << "with autograd it is torch::softmax";
}

// Per-head products and softmax with LibTorch's kernels: what fusedAttention must give.
torch::Tensor perHeadAttention(const torch::Tensor& q, const torch::Tensor& k,
                               const torch::Tensor& v, int64_t heads, double scale) {
  const int64_t n = q.size(0), lq = q.size(1), lk = k.size(1), d = q.size(2), dh = d / heads;
  auto split = [&](const torch::Tensor& t, int64_t l) {
    return t.reshape({n, l, heads, dh}).transpose(1, 2);
  };
  auto scores = torch::matmul(split(q, lq) * scale, split(k, lk).transpose(-2, -1));
  return torch::matmul(torch::softmax(scores, -1), split(v, lk))
      .transpose(1, 2)
      .reshape({n, lq, d});
}

TEST(FusedAttention, MatchesPerHeadProductsAndSoftmax) {
  torch::manual_seed(8);
  torch::NoGradGuard no_grad;
  // The map decoder's inter-instance (20 x 100) and intra-instance (100 x 20) shapes, the agent
  // queries, sizes that are no multiple of the 16-lane loops, and the unmasked ablation's 2,000
  // map points as keys (longer than one pass of the products); scores up to about +-60.
  for (const auto& [n, lq, lk, d, heads] : {std::tuple{20, 100, 100, 64, 4},
                                            {100, 20, 20, 64, 4},
                                            {1, 50, 50, 64, 4},
                                            {3, 7, 5, 12, 3},
                                            {2, 1, 33, 8, 2},
                                            {4, 17, 1, 16, 1},
                                            {1, 40, 2000, 64, 4}}) {
    const auto q = torch::randn({n, lq, d}) * 4, k = torch::randn({n, lk, d}) * 4;
    const auto v = torch::randn({n, lk, d});
    ASSERT_TRUE(usesFusedAttention(q, k, v));
    const auto got = fusedAttention(q, k, v, heads, 0.25);
    EXPECT_EQ(got.sizes(), q.sizes());
    EXPECT_LT(maxDiff(got, perHeadAttention(q, k, v, heads, 0.25)), 1e-4)
        << n << " x " << lq << " x " << lk << " x " << d << " / " << heads;
  }
  // Queries and keys as narrow views of one joint projection (row stride 2d).
  const auto qk = torch::randn({10, 20, 128}), v = torch::randn({10, 20, 64});
  const auto q = qk.narrow(2, 0, 64), k = qk.narrow(2, 64, 64);
  EXPECT_LT(maxDiff(fusedAttention(q, k, v, 4, 0.25), perHeadAttention(q, k, v, 4, 0.25)), 1e-5);
}

TEST(FusedAttention, OnlyWithoutAutograd) {
  const auto x = torch::randn({2, 5, 8}, torch::requires_grad());
  EXPECT_FALSE(usesFusedAttention(x, x, x));
  EXPECT_THROW(fusedAttention(x, x, x, 2, 1.0), c10::Error);
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(usesFusedAttention(x, x, x));
  EXPECT_FALSE(usesFusedAttention(x, x.narrow(1, 0, 4), x)) << "keys and values differ in length";
  EXPECT_FALSE(usesFusedAttention(x.to(torch::kDouble), x, x));
  const auto one = torch::randn({1, 1, 8}), many = torch::randn({1, kAttentionMaxKeys + 1, 8});
  EXPECT_FALSE(usesFusedAttention(one, many, many)) << "a long key set";
  const auto most = many.narrow(1, 0, kAttentionMaxKeys);
  EXPECT_TRUE(usesFusedAttention(one, most, most));
}

TEST(SampleAroundReferences, EqualsGridSamplerAtTheOffsetsWeightedBySoftmax) {
  torch::manual_seed(7);
  torch::NoGradGuard no_grad;
  const int64_t b = 2, heads = 4, dh = 3, h = 7, w = 9, n = 11, k = 5, c = heads * dh;
  const auto value = torch::randn({b, h, w, c});                 // channels last
  const auto offsets = torch::randn({b, n, heads * k * 2}) * 3;  // some points off the map
  const auto logits = torch::randn({b, n, heads * k}) * 2;
  const auto reference = torch::rand({b, n, 2});
  // BevSamplingAttention's LibTorch path.
  const auto scale = torch::tensor({1.0 / double(w), 1.0 / double(h)});
  const auto loc = reference.view({b, n, 1, 1, 2}) + offsets.view({b, n, heads, k, 2}) * scale;
  const auto grid = (loc * 2 - 1).permute({0, 2, 1, 3, 4}).reshape({b * heads, n, k, 2});
  const auto per_head = value.view({b, h, w, heads, dh}).permute({0, 3, 4, 1, 2});
  const auto sampled = torch::grid_sampler(per_head.reshape({b * heads, dh, h, w}), grid, 0, 0,
                                           false);  // (B*h, dh, N, K)
  const auto weights = torch::softmax(logits.view({b, n, heads, k}), -1)
                           .permute({0, 2, 1, 3})
                           .reshape({b * heads, 1, n, k});
  const auto want = (sampled * weights).sum(-1).view({b, c, n}).transpose(1, 2);
  const auto got = sampleAroundReferences(value, offsets, logits, reference, heads);
  ASSERT_EQ(got.sizes(), want.sizes());
  EXPECT_LT(maxDiff(got, want), 1e-5);
  EXPECT_GT(want.abs().max().item<double>(), 0.1);
  EXPECT_THROW(sampleAroundReferences(value, offsets, logits, reference, 3), std::exception);
}

TEST(LiftToQueries, EqualsEachViewSampledWeightedAndAdded) {
  torch::manual_seed(8);
  torch::NoGradGuard no_grad;
  const int64_t b = 2, views = 3, c = 6, h = 5, w = 8, q = 13, z = 4;
  const auto value = torch::randn({b * views, c, h, w});
  auto grid = torch::rand({b * views, q, z, 2}) * 2.4 - 1.2;  // some points outside the image
  grid.select(2, 0).fill_(-2.0);                              // as the encoder marks invalid ones
  auto weights = torch::rand({b, q, views, z});
  weights.select(3, 1).zero_();                                        // skipped points
  const auto sampled = torch::grid_sampler(value, grid, 0, 0, false);  // (B*S, C, Q, Z)
  const auto per_view = (sampled * weights.permute({0, 2, 1, 3}).reshape({b * views, 1, q, z}))
                            .sum(-1)
                            .view({b, views, c, q});
  const auto want = per_view.sum(1).transpose(1, 2);  // (B, Q, C)
  const auto got = liftToQueries(value.permute({0, 2, 3, 1}), grid, weights);
  ASSERT_EQ(got.sizes(), want.sizes());
  EXPECT_LT(maxDiff(got, want), 1e-5);
  EXPECT_GT(want.abs().max().item<double>(), 0.1);
  EXPECT_THROW(liftToQueries(value, grid, weights.narrow(2, 0, 2)), std::exception);
}

InvDriverConfig cpuConfig() { return cpuProfile(); }  // the shipped model's size

void expectSameOutputs(const ModelOutput& a, const ModelOutput& b, double tol) {
  EXPECT_LT(maxDiff(a.bev, b.bev), tol);
  EXPECT_LT(maxDiff(a.plan, b.plan), tol);
  EXPECT_LT(maxDiff(a.map_points, b.map_points), tol);
  EXPECT_LT(maxDiff(a.map_logits, b.map_logits), tol);
  EXPECT_LT(maxDiff(a.agent_boxes, b.agent_boxes), tol);
  EXPECT_LT(maxDiff(a.agent_logits, b.agent_logits), tol);
  EXPECT_LT(maxDiff(a.motion, b.motion), tol);
  EXPECT_LT(maxDiff(a.motion_logits, b.motion_logits), tol);
}

// Two models with the same weights in eval mode: fast kernels, and LibTorch's own.
struct ModelPair {
  InvDriverModel fast{nullptr}, reference{nullptr};
  ModelPair(const InvDriverConfig& c, uint64_t seed) {
    torch::manual_seed(seed);
    fast = InvDriverModel(c);
    torch::manual_seed(seed);
    reference = InvDriverModel(c);
    fast->eval();
    reference->eval();
    reference->setReferenceKernels(true);
  }
};

TEST(FastInference, ReferenceKernelsGiveTheSameOutputs) {
  const InvDriverConfig c = cpuConfig();
  auto [fast, reference] = ModelPair(c, 3);
  torch::manual_seed(4);
  const ModelInput in = randomInput(c, 2);  // two frames: the batch index of every kernel
  torch::InferenceMode guard;
  const ModelOutput a = fast(in), b = reference(in);
  expectSameOutputs(a, b, 1e-4);
  expectSameOutputs(fast(in), a, 1e-6);  // the cached queries, reused
}

// CTest runs this file three times: on the widest instruction set, with INVD_ISA=avx2 and with
// INVD_ISA=sse2 (tests/planner/CMakeLists.txt); every path must give LibTorch's outputs above.
TEST(FastInference, RunsOnTheInstructionSetAsked) {
  const char* asked = std::getenv("INVD_ISA");
  const std::string isa = kernelIsa();
  if (isa == "baseline") GTEST_SKIP() << "the kernels are compiled once in this build";
  if (asked && *asked)
    EXPECT_EQ(isa, asked);
  else
    EXPECT_TRUE(isa == "avx512" || isa == "avx2" || isa == "sse2") << isa;
}

TEST(FastInference, TheCachedMapQueriesFollowAParameterChange) {
  const InvDriverConfig c = cpuConfig();
  auto [fast, reference] = ModelPair(c, 5);
  const ModelInput in = randomInput(c, 1);
  torch::NoGradGuard no_grad;
  const auto before = fast(in).map_points.clone();
  for (auto* m : {&fast, &reference}) (*m)->map_decoder->instance_embed.add_(0.5);
  const auto after = fast(in).map_points;
  EXPECT_GT(maxDiff(before, after), 1e-3) << "a stale cache would give the old points";
  EXPECT_LT(maxDiff(after, reference(in).map_points), 1e-4);
}

TEST(FastInference, TheCachedRigVisibilityFollowsTheExtrinsics) {
  const InvDriverConfig c = cpuConfig();
  auto [fast, reference] = ModelPair(c, 6);
  ModelInput in = randomInput(c, 1);
  torch::NoGradGuard no_grad;
  const auto before = fast(in).bev.clone();
  // Every camera 0.8 m higher (ego z up; the translation of ego -> camera): the pillar points land
  // in other pixels.
  in.extrinsics = in.extrinsics.clone();
  in.extrinsics.select(-1, 3).narrow(-1, 0, 3) +=
      torch::matmul(in.extrinsics.narrow(-2, 0, 3).narrow(-1, 0, 3),
                    torch::tensor({0.0f, 0.0f, -0.8f}).view({3, 1}))
          .squeeze(-1);
  const auto after = fast(in).bev;
  EXPECT_GT(maxDiff(after, before), 1e-3);
  EXPECT_LT(maxDiff(after, reference(in).bev), 1e-4) << "a stale cache keeps the old visibility";
}

TEST(PlannerProfile, NamesEveryStageAndCountsMultiplyAdds) {
  const std::string before_core = blasCore();
  const InferenceProfile p = profileInference(cpuConfig(), 1, 1, 1);
  std::vector<std::string> top;
  double stage_macs = 0;
  for (const auto& s : p.stages) {
    if (s.op.find('/') == std::string::npos) top.push_back(s.op);
    stage_macs += s.macs;
    EXPECT_GE(s.wall_ms, 0) << s.op;
  }
  EXPECT_EQ(top, (std::vector<std::string>{"invd::preprocess", "invd::backbone",
                                           "invd::bev_encoder", "invd::map_decoder",
                                           "invd::agent_decoder", "invd::motion_decoder",
                                           "invd::planning_head", "invd::postprocess"}));
  EXPECT_GT(p.macs, 1e8);
  EXPECT_NEAR(stage_macs, p.macs, 0.01 * p.macs) << "every product runs inside a stage";
  EXPECT_GT(p.unprofiled_call_ms, 0);
  ASSERT_FALSE(p.ops.empty());
  EXPECT_GE(p.ops.front().self_ms, p.ops.back().self_ms);
  EXPECT_NE(profileMarkdown(p).find("invd::backbone"), std::string::npos);
  // The ceiling the GFLOP/s are read against: a product that ran.
  EXPECT_GT(p.ceiling.sgemm_gflops, 0.1);
  // ... and the ceiling of the kernels' own width: measured with OpenBLAS's core of that width,
  // after which the process runs the core it ran before.
  EXPECT_GT(p.ceiling.path_sgemm_gflops, 0.1);
  if (!blasCore().empty()) {
    const std::string widest = kernelIsaLevel() == 4 ? avx512BlasCore() : "Haswell";
    if (kernelIsaLevel() >= 3) {
      EXPECT_EQ(p.ceiling.path_blas_core, widest) << kernelIsa();
    }
    EXPECT_EQ(blasCore(), before_core);
  }
  EXPECT_NE(profileMarkdown(p).find("GFLOP/s"), std::string::npos);
  // The own kernels' products are counted too: LibTorch's kernels do the same multiply-adds, plus
  // what the fast path caches. That is the map decoder's query initialisation (its q, k, v and
  // output projections, its two attention products, and the 2-output reference layer), the BEV
  // cells' position encoding (a 32 -> d -> d MLP) and the projection of every pillar point into
  // the six cameras (4x4 extrinsics, then 3x3 intrinsics).
  const InvDriverConfig c = cpuConfig();
  const double n = double(c.map_instances) * c.map_points, d = c.embed_dim;
  const double query_init = 4 * n * d * d + 2 * n * c.map_points * d + n * d * 2;
  const double cells = double(c.bev_size_x) * c.bev_size_y;
  const double points = cells * double(c.pillar_heights.size());
  const double bev_constants =
      cells * (32 * d + d * d) + double(c.num_cameras) * points * (4 * 4 + 3 * 3);
  const InferenceProfile ref = profileInference(c, 1, 1, 1, /*reference_kernels=*/true);
  EXPECT_NEAR(ref.macs - p.macs, query_init + bev_constants, 1e-6 * ref.macs);
}

// --weights of `bench planner --profile`: a checkpoint is profiled with the config stored in it,
// and its calls are one planning tick apart, so a temporal model warps its previous tick's BEV
// (one more grid sample per call) as it does in closed loop.
TEST(PlannerProfile, AProfiledCheckpointRunsItsOwnModelAndFusesItsLastTick) {
  InvDriverConfig c = cpuConfig();
  c.temporal_bev = true;
  c.route_points = true;  // as the shipped camera model: the synthetic observation has a route
  torch::manual_seed(4);
  InvDriverModel model(c);
  const std::string path = std::string(INVD_BINARY_DIR) + "/profiled_temporal.ckpt";
  saveCheckpoint(path, model);
  const InferenceProfile temporal = profileInference(cpuConfig(), 1, 1, 1, false, path);
  const InferenceProfile single = profileInference(cpuConfig(), 1, 1, 1);
  std::remove(path.c_str());
  auto hasStage = [](const InferenceProfile& p, const std::string& name) {
    for (const auto& s : p.stages)
      if (s.op == name) return true;
    return false;
  };
  EXPECT_TRUE(hasStage(temporal, "invd::temporal_fusion"));
  EXPECT_FALSE(hasStage(single, "invd::temporal_fusion"));
  auto calls = [](const InferenceProfile& p, const std::string& op) {
    for (const auto& r : p.ops)
      if (r.op == op) return r.calls;
    return int64_t(0);
  };
  EXPECT_EQ(calls(temporal, "aten::grid_sampler_2d"), calls(single, "aten::grid_sampler_2d") + 1);
}

}  // namespace
}  // namespace invd
