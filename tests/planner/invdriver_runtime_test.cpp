// Process-wide run-time settings: freed memory stays in the heap, OpenBLAS's kernel family can be
// read and switched, and the planner's own kernels run on LibTorch's threads.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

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

#if defined(__GLIBC__)
// Large blocks come from the heap and stay there when freed: no mapping of their own (which
// glibc would unmap on free), and the freed bytes are still the process's afterwards.
TEST(RetainFreedMemory, LargeBlocksStayInTheHeap) {
  ASSERT_TRUE(retainFreedMemory());
  const size_t bytes = size_t(96) << 20;  // above glibc's largest mmap threshold (32 MB)
  const size_t mapped_before = mallinfo2().hblkhd;
  void* block = std::malloc(bytes);
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, bytes);
  EXPECT_EQ(mallinfo2().hblkhd, mapped_before) << "the block was mmapped";
  std::free(block);
  EXPECT_GE(mallinfo2().fordblks, bytes) << "the freed block left the heap";
  const auto t = torch::ones({int64_t(bytes / 4)});  // a tensor of that size takes it again
  EXPECT_EQ(mallinfo2().hblkhd, mapped_before);
}
#endif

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
