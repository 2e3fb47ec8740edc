// The planner's own linear layer gives LibTorch's linear (and ReLU), and leaves what it does not
// take to LibTorch.
#include <gtest/gtest.h>

#include <tuple>

#include "planner/invdriver/fast/fast_linear.h"

namespace invd {
namespace {

double maxDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

TEST(LinearRows, MatchesLibTorchOnTheDecodersShapes) {
  torch::manual_seed(21);
  torch::NoGradGuard no_grad;
  // The map queries' widths, and rows and outputs that fill no register block (8 x 32).
  for (const auto& [rows, k, n] : {std::tuple{2000, 64, 64},
                                   {2000, 64, 128},
                                   {2000, 128, 64},
                                   {1250, 64, 30},
                                   {67, 5, 16},
                                   {131, 200, 77}}) {
    const auto x = torch::randn({1, rows, k}), w = torch::randn({n, k}), b = torch::randn({n});
    ASSERT_TRUE(usesFastLinear(x, w));
    const auto want = torch::linear(x, w, b);
    const auto got = linearRows(x, w, b);
    ASSERT_EQ(got.sizes(), want.sizes());
    EXPECT_LT(maxDiff(got, want), 1e-4 * (1 + want.abs().max().item<double>()))
        << rows << "x" << k << "->" << n;
    EXPECT_LT(maxDiff(linearRows(x, w, b, /*relu=*/true), torch::relu(want)),
              1e-4 * (1 + want.abs().max().item<double>()));
    EXPECT_LT(maxDiff(linearRows(x, w, {}), torch::linear(x, w)), 1e-3);
  }
}

TEST(LinearRows, ReadsStridedRowsAndViewsOfOneProjection) {
  torch::manual_seed(22);
  torch::NoGradGuard no_grad;
  const auto joint = torch::randn({2, 300, 128});
  const auto x = joint.narrow(2, 64, 64);  // rows 128 floats apart
  const auto w = torch::randn({48, 64}), b = torch::randn({48});
  ASSERT_TRUE(usesFastLinear(x, w));
  EXPECT_LT(maxDiff(linearRows(x, w, b), torch::linear(x, w, b)), 1e-4);
  // Rows of a transposed or expanded tensor are not one strided run: LibTorch's path.
  const auto t = torch::randn({64, 300}).t();
  EXPECT_FALSE(usesFastLinear(t, w));
  const auto e = torch::randn({1, 300, 64}).expand({3, 300, 64});
  EXPECT_FALSE(usesFastLinear(e, w));
  EXPECT_LT(maxDiff(linearRows(e, w, b), torch::linear(e, w, b)), 1e-6);
}

TEST(LinearRows, LeavesNarrowOutputsFewRowsAndAutogradToLibTorch) {
  torch::manual_seed(23);
  const auto x = torch::randn({500, 64}), w = torch::randn({2, 64}), b = torch::randn({2});
  {
    torch::NoGradGuard no_grad;
    EXPECT_FALSE(usesFastLinear(x, w));                                        // 2 outputs
    EXPECT_FALSE(usesFastLinear(x.narrow(0, 0, 10), torch::randn({64, 64})));  // 10 rows
    EXPECT_TRUE(usesFastLinear(x, torch::randn({64, 64})));
  }
  const auto wg = torch::randn({64, 64}).requires_grad_();
  EXPECT_FALSE(usesFastLinear(x, wg));
  auto y = linearRows(x, wg, {}, /*relu=*/true);
  y.sum().backward();
  ASSERT_TRUE(wg.grad().defined());
  EXPECT_GT(wg.grad().abs().sum().item<double>(), 0.0);
}

}  // namespace
}  // namespace invd
