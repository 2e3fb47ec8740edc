#include "planner/invdriver/fast_kernels.h"

#include <ATen/Parallel.h>
#include <ATen/record_function.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace invd {
namespace {

using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr int64_t kMinMatrices = 8;
constexpr int64_t kMaxMacs = 64 * 64 * 64;
// Eigen (SSE2 here) beat LibTorch's BLAS for (100x16)@(16x100) by 5x and lost for
// (100x100)@(100x16) by 2x: long inner dimensions go to torch.
constexpr int64_t kMaxInner = 32;

}  // namespace

bool usesSmallMatmul(const torch::Tensor& a, const torch::Tensor& b) {
  if (a.dim() < 3 || a.dim() != b.dim()) return false;
  if (torch::GradMode::is_enabled()) return false;  // training keeps LibTorch's exact kernels
  if (a.scalar_type() != torch::kFloat || b.scalar_type() != torch::kFloat) return false;
  if (!a.device().is_cpu() || !b.device().is_cpu()) return false;
  for (int64_t d = 0; d + 2 < a.dim(); ++d)
    if (a.size(d) != b.size(d)) return false;
  const int64_t m = a.size(-2), k = a.size(-1), n = b.size(-1);
  if (b.size(-2) != k) return false;
  const int64_t count = a.numel() / std::max<int64_t>(m * k, 1);
  return count >= kMinMatrices && m * k * n <= kMaxMacs && k <= kMaxInner;
}

torch::Tensor batchedMatmul(const torch::Tensor& a, const torch::Tensor& b) {
  if (!usesSmallMatmul(a, b)) return torch::matmul(a, b);
  RECORD_FUNCTION(kSmallMatmulProfileName, std::vector<c10::IValue>({a, b}));  // for the profiler
  const int64_t m = a.size(-2), k = a.size(-1), n = b.size(-1);
  const auto ac = a.contiguous(), bc = b.contiguous();
  std::vector<int64_t> shape(a.sizes().begin(), a.sizes().end());
  shape.back() = n;
  auto out = torch::empty(shape, a.options());
  const int64_t count = a.numel() / (m * k);
  const float* pa = ac.data_ptr<float>();
  const float* pb = bc.data_ptr<float>();
  float* po = out.data_ptr<float>();
  // About 16k multiply-adds per task, so that small problems stay on one thread.
  const int64_t grain = std::max<int64_t>(1, 16384 / std::max<int64_t>(m * k * n, 1));
  at::parallel_for(0, count, grain, [&](int64_t begin, int64_t end) {
    for (int64_t i = begin; i < end; ++i) {
      Eigen::Map<const RowMajor> ma(pa + i * m * k, m, k);
      Eigen::Map<const RowMajor> mb(pb + i * k * n, k, n);
      Eigen::Map<RowMajor> mo(po + i * m * n, m, n);
      mo.noalias() = ma * mb;
    }
  });
  return out;
}

torch::Tensor weightedBilinearSample(const torch::Tensor& value, const torch::Tensor& grid,
                                     const torch::Tensor& weights) {
  TORCH_CHECK(value.dim() == 4 && grid.dim() == 4 && grid.size(3) == 2 && weights.dim() == 3,
              "weightedBilinearSample: value (N, H, W, C), grid (N, Q, K, 2), weights (N, Q, K)");
  const int64_t n = value.size(0), h = value.size(1), w = value.size(2), c = value.size(3);
  const int64_t q = grid.size(1), k = grid.size(2);
  TORCH_CHECK(
      grid.size(0) == n && weights.size(0) == n && weights.size(1) == q && weights.size(2) == k,
      "weightedBilinearSample: the sizes of value, grid and weights disagree");
  TORCH_CHECK(!torch::GradMode::is_enabled(), "weightedBilinearSample: no autograd");
  const auto vc = value.to(torch::kFloat).contiguous();
  const auto gc = grid.to(torch::kFloat).contiguous(), wc = weights.to(torch::kFloat).contiguous();
  auto out = torch::empty({n, c, q}, value.options().dtype(torch::kFloat));
  const float* pv = vc.data_ptr<float>();
  const float* pg = gc.data_ptr<float>();
  const float* pw = wc.data_ptr<float>();
  float* po = out.data_ptr<float>();
  at::parallel_for(0, n * q, 64, [&](int64_t begin, int64_t end) {
    std::vector<float> acc(static_cast<size_t>(c), 0.0f);
    for (int64_t i = begin; i < end; ++i) {
      const int64_t m = i / q, j = i % q;
      std::fill(acc.begin(), acc.end(), 0.0f);
      for (int64_t p = 0; p < k; ++p) {
        const float* g = pg + (i * k + p) * 2;
        const float weight = pw[i * k + p];
        // grid_sampler's source index with align_corners false: ((g + 1) * size - 1) / 2.
        const float x = ((g[0] + 1.0f) * float(w) - 1.0f) * 0.5f;
        const float y = ((g[1] + 1.0f) * float(h) - 1.0f) * 0.5f;
        const float x0f = std::floor(x), y0f = std::floor(y);
        const int64_t x0 = int64_t(x0f), y0 = int64_t(y0f);
        const float fx = x - x0f, fy = y - y0f;
        for (int dy = 0; dy < 2; ++dy) {
          const int64_t yi = y0 + dy;
          if (yi < 0 || yi >= h) continue;
          for (int dx = 0; dx < 2; ++dx) {
            const int64_t xi = x0 + dx;
            if (xi < 0 || xi >= w) continue;
            const float cw = weight * (dx ? fx : 1.0f - fx) * (dy ? fy : 1.0f - fy);
            const float* v = pv + ((m * h + yi) * w + xi) * c;
            for (int64_t ch = 0; ch < c; ++ch) acc[size_t(ch)] += cw * v[ch];
          }
        }
      }
      for (int64_t ch = 0; ch < c; ++ch) po[(m * c + ch) * q + j] = acc[size_t(ch)];
    }
  });
  return out;
}

torch::Tensor softmaxLastDim(const torch::Tensor& x) {
  const int64_t n = x.dim() > 0 ? x.size(-1) : 0;
  if (torch::GradMode::is_enabled() || x.scalar_type() != torch::kFloat || !x.device().is_cpu() ||
      (n >= 16 && n <= 32))
    return torch::softmax(x, -1);
  auto e = (x - x.amax(-1, true)).exp_();
  return e.div_(e.sum(-1, true));
}

}  // namespace invd
