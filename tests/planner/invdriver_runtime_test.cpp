// Process-wide run-time settings: OpenBLAS's kernel family can be read and switched, and the
// planner's own kernels run on LibTorch's threads.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "planner/invdriver/fast/fast_kernels.h"
#include "planner/invdriver/runtime.h"

namespace invd {
namespace {

// A 96 x 96 product through LibTorch's BLAS against a double-precision loop.
double productError() {
  torch::manual_seed(3);
  const auto a = torch::randn({96, 96}), b = torch::randn({96, 96});
  const auto c = torch::mm(a, b);
  const auto exact = torch::mm(a.to(torch::kDouble), b.to(torch::kDouble));
  return (c.to(torch::kDouble) - exact).abs().max().item<double>();
}

TEST(BlasCore, SwitchesToTheAvx512KernelsAndBack) {
  const std::string start = blasCore();
  if (start.empty()) GTEST_SKIP() << "the BLAS is not OpenBLAS with run-time dispatch";
  const std::string fast = avx512BlasCore();
  if (fast.empty()) GTEST_SKIP() << "no AVX-512 here";
  ASSERT_TRUE(selectBlasCore(fast));
  EXPECT_EQ(blasCore(), fast);
  EXPECT_LT(productError(), 1e-3);
  ASSERT_TRUE(selectBlasCore("Haswell"));
  EXPECT_EQ(blasCore(), "Haswell");
  EXPECT_LT(productError(), 1e-3);
  ASSERT_TRUE(selectBlasCore(start));
  EXPECT_EQ(blasCore(), start);
}

TEST(BlasCore, RefusesUnknownNamesAndChangesNothing) {
  const std::string start = blasCore();
  EXPECT_FALSE(selectBlasCore("NoSuchCore"));
  EXPECT_FALSE(selectBlasCore(""));
  EXPECT_EQ(blasCore(), start);
  EXPECT_LT(productError(), 1e-3);
}

TEST(FastKernels, RunOnLibTorchsThreads) {
  const int previous = at::get_num_threads();
  at::set_num_threads(2);
  EXPECT_EQ(parallelForThreads(8), 2);
  at::set_num_threads(1);
  EXPECT_EQ(parallelForThreads(8), 1);
  at::set_num_threads(previous);
}

}  // namespace
}  // namespace invd
