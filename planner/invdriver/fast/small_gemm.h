// The small dense kernels that the planner's attention kernels share (fast_kernels.cpp,
// attention_grad.cpp): a register-blocked row-major product, a row's maximum and e^x for x <= 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace invd {

// The inner dimension gemmRowMajor runs through in one pass over a block of outputs (a longer one
// takes several), and the longest head width the attention kernels take.
inline constexpr int64_t kGemmMaxInner = 128;

// The longest key set the attention kernels take (fast_kernels.cpp, attention_grad.cpp): their
// scratch holds a block of 32 query rows' scores, 1 MB at this bound. The unmasked ablation's
// longest is the map decoder's 2,000 points.
inline constexpr int64_t kAttentionMaxKeys = 8192;

// c (m x n) = a (m x k) b (k x n), all row-major and dense; compiled for AVX-512, AVX2 and SSE2
// and run on kernelIsa()'s (per_isa.h). Each output sums its k products in order.
void gemmRowMajor(const float* __restrict a, const float* __restrict b, float* __restrict c,
                  int64_t m, int64_t k, int64_t n);

// The largest of x[0], ..., x[n - 1] (n >= 1), taken in 16 partial maxima so that the loop
// vectorises: a maximum does not depend on the order it is taken in.
__attribute__((always_inline)) inline float maxOf(const float* x, int64_t n) {
  constexpr int64_t kLanes = 16;
  float part[kLanes];
  std::fill(part, part + kLanes, x[0]);
  int64_t j = 0;
  for (; j + kLanes <= n; j += kLanes)
    for (int64_t l = 0; l < kLanes; ++l) part[l] = std::max(part[l], x[j + l]);
  float top = *std::max_element(part, part + kLanes);
  for (; j < n; ++j) top = std::max(top, x[j]);
  return top;
}

// e^x for x <= 0 (softmax after its maximum is taken off), in plain arithmetic that the
// compiler vectorises: x = n ln2 + r with |r| <= ln2 / 2, e^r by its degree-6 Taylor polynomial
// (relative error below 2e-7, float rounding), 2^n from the exponent bits. Below -87 (e^-87 is
// 1.6e-38, near the smallest normal float) it is 0, so that no weight is denormal: products of
// denormals are slow, and a softmax sum (>= 1) cannot tell.
inline float expNonPositive(float x) {
  const float y = std::max(x, -87.0f);
  const float n = std::nearbyint(y * 1.44269504f);
  const float r = (y - n * 0.693145751953125f) - n * 1.428606765330187e-6f;
  float p = 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  const int32_t bits = (int32_t(n) + 127) << 23;
  float two_n;
  std::memcpy(&two_n, &bits, sizeof two_n);
  return x < -87.0f ? 0.0f : p * two_n;
}

}  // namespace invd
