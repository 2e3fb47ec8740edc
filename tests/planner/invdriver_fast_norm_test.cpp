// The fused GroupNorm-ReLU of the convolution blocks gives LibTorch's group_norm, add and relu;
// the fused residual LayerNorm of the decoders gives LibTorch's add and layer_norm.
#include <gtest/gtest.h>

#include <tuple>

#include "planner/invdriver/fast/fast_norm.h"

namespace invd {
namespace {

double maxDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

TEST(GroupNormRelu, MatchesLibTorchOnChannelsLastInput) {
  torch::manual_seed(11);
  torch::NoGradGuard no_grad;
  // The backbone's and BEV's shapes, and channels that do not fill a vector.
  for (const auto& [n, c, h, w, groups] :
       {std::tuple{6, 16, 50, 88, 8}, {1, 64, 25, 50, 8}, {2, 12, 5, 7, 4}, {3, 5, 4, 3, 5}}) {
    const auto x =
        (torch::randn({n, c, h, w}) * 3 + 1).contiguous(torch::MemoryFormat::ChannelsLast);
    const auto r = torch::randn({n, c, h, w}).contiguous(torch::MemoryFormat::ChannelsLast);
    const auto weight = torch::randn({c}), bias = torch::randn({c});
    ASSERT_TRUE(usesFusedGroupNorm(x, r));
    const auto want = torch::relu(torch::group_norm(x, groups, weight, bias, 1e-5));
    const auto got = groupNormRelu(x, groups, weight, bias, 1e-5);
    EXPECT_TRUE(got.is_contiguous(torch::MemoryFormat::ChannelsLast));
    EXPECT_LT(maxDiff(got, want), 1e-4) << n << "x" << c << "x" << h << "x" << w;
    EXPECT_GT((got == 0).sum().item<int64_t>(), 0) << "some outputs below zero are cut";
    const auto want_r = torch::relu(r + torch::group_norm(x, groups, weight, bias, 1e-5));
    EXPECT_LT(maxDiff(groupNormRelu(x, groups, weight, bias, 1e-5, r), want_r), 1e-4);
  }
}

TEST(GroupNormRelu, LeavesOtherLayoutsAndAutogradToLibTorch) {
  torch::manual_seed(12);
  const auto x = torch::randn({2, 8, 4, 4});
  const auto weight = torch::randn({8}), bias = torch::randn({8});
  {
    torch::NoGradGuard no_grad;
    EXPECT_FALSE(usesFusedGroupNorm(x, {}));  // not channels last
    EXPECT_FALSE(usesFusedGroupNorm(x.contiguous(torch::MemoryFormat::ChannelsLast), x));
    const auto want = torch::relu(torch::group_norm(x, 4, weight, bias, 1e-5));
    EXPECT_LT(maxDiff(groupNormRelu(x, 4, weight, bias, 1e-5), want), 1e-6);
  }
  const auto xl = x.contiguous(torch::MemoryFormat::ChannelsLast).requires_grad_();
  EXPECT_FALSE(usesFusedGroupNorm(xl, {}));
  auto y = groupNormRelu(xl, 4, weight, bias, 1e-5);
  y.sum().backward();
  EXPECT_TRUE(xl.grad().defined());
}

TEST(ResidualLayerNorm, MatchesLibTorchsAddAndLayerNorm) {
  torch::manual_seed(13);
  torch::NoGradGuard no_grad;
  // The decoders' rows, and widths that fill no vector.
  for (const auto& [rows, d] : {std::tuple{2000, 64}, {1250, 64}, {7, 5}, {33, 100}}) {
    const auto x = torch::randn({1, rows, d}) * 4 + 2, y = torch::randn({1, rows, d});
    const auto weight = torch::randn({d}), bias = torch::randn({d});
    ASSERT_TRUE(usesFusedLayerNorm(x, y));
    const auto want = torch::layer_norm(x + y, {d}, weight, bias, 1e-5);
    EXPECT_LT(maxDiff(residualLayerNorm(x, y, weight, bias, 1e-5), want), 1e-4) << rows << "x" << d;
    EXPECT_LT(
        maxDiff(residualLayerNorm(x, y, {}, {}, 1e-5), torch::layer_norm(x + y, {d}, {}, {}, 1e-5)),
        1e-4);
    torch::nn::LayerNorm module(torch::nn::LayerNormOptions({d}));
    module->weight.copy_(weight);
    module->bias.copy_(bias);
    EXPECT_LT(maxDiff(residualLayerNorm(x, y, *module), module(x + y)), 1e-4);
  }
}

TEST(ResidualLayerNorm, LeavesStridedInputAndAutogradToLibTorch) {
  torch::manual_seed(14);
  const auto x = torch::randn({50, 64}), weight = torch::randn({64}), bias = torch::randn({64});
  const auto strided = torch::randn({50, 128}).narrow(1, 0, 64);
  {
    torch::NoGradGuard no_grad;
    EXPECT_FALSE(usesFusedLayerNorm(x, strided));
    EXPECT_FALSE(usesFusedLayerNorm(x, x.narrow(0, 0, 10)));
    EXPECT_LT(maxDiff(residualLayerNorm(x, strided, weight, bias, 1e-5),
                      torch::layer_norm(x + strided, {64}, weight, bias, 1e-5)),
              1e-6);
    torch::nn::LayerNorm wide(torch::nn::LayerNormOptions({2, 64}));  // two dimensions
    const auto x3 = x.view({25, 2, 64});
    EXPECT_LT(maxDiff(residualLayerNorm(x3, x3, *wide), wide(x3 + x3)), 1e-6);
  }
  const auto xg = x.clone().requires_grad_();
  EXPECT_FALSE(usesFusedLayerNorm(xg, x));
  residualLayerNorm(xg, x, weight, bias, 1e-5).pow(2).sum().backward();
  ASSERT_TRUE(xg.grad().defined());
  EXPECT_GT(xg.grad().abs().sum().item<double>(), 0.0);
}

}  // namespace
}  // namespace invd
