#include "planner/invdriver/fast/fast_kernels.h"

#include <ATen/Parallel.h>
#include <ATen/record_function.h>
#include <torch/csrc/autograd/custom_function.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "planner/invdriver/fast/per_isa.h"
#include "planner/invdriver/fast/small_gemm.h"

namespace invd {
namespace {

constexpr int64_t kMinMatrices = 8;
constexpr int64_t kMaxMacs = 64 * 64 * 64;
constexpr int64_t kMaxInner = kGemmMaxInner;
// Measured one thread against LibTorch's OpenBLAS (AVX-512), 80 or 400 matrices: this loop wins
// by 1.5x for (100x100)@(100x16), 2.5x for (20x16)@(16x20) and 5x for (20x20)@(20x16), and
// loses by 1.3x for (100x16)@(16x100): wide outputs go to torch.
constexpr int64_t kMaxCols = 32;

constexpr int64_t kLanes = 16;
constexpr int64_t kMaxFusedKeys = kAttentionMaxKeys;
constexpr int64_t kQueryBlock = 32;  // query rows whose scores are in the scratch at once

// Softmax of each of `rows` rows of n floats, in place. Maximum and sum in kLanes partial
// results, so that their loops vectorise.
INVD_ISA_BODY void softmaxRowsBody(float* __restrict s, int64_t rows, int64_t n) {
  for (int64_t r = 0; r < rows; ++r, s += n) {
    const float top = maxOf(s, n);
    int64_t j = 0;
    for (; j < n; ++j) s[j] = expNonPositive(s[j] - top);
    float part[kLanes];
    std::fill(part, part + kLanes, 0.0f);
    for (j = 0; j + kLanes <= n; j += kLanes)
      for (int64_t l = 0; l < kLanes; ++l) part[l] += s[j + l];
    float sum = 0.0f;
    for (float x : part) sum += x;
    for (; j < n; ++j) sum += s[j];
    const float inv = 1.0f / sum;
    for (j = 0; j < n; ++j) s[j] *= inv;
  }
}
INVD_PER_ISA_DISPATCH(softmaxRows, (float* __restrict s, int64_t rows, int64_t n), (s, rows, n))

// The scratch one head needs: its keys transposed, its values, and per block of queries the
// queries, scores and outputs.
int64_t headScratch(int64_t lk, int64_t dh) { return 2 * lk * dh + kQueryBlock * (2 * dh + lk); }

// One head of one matrix: out rows (lq x dh, row stride so) = softmax(scale q k^T) v, with q, k,
// v rows of dh floats at row strides sq, sk, sv; both products are gemmRowMajor's.
INVD_ISA_BODY void attendHeadBody(const float* q, const float* k, const float* v, float* out,
                                  int64_t lq, int64_t lk, int64_t dh, int64_t sq, int64_t sk,
                                  int64_t sv, int64_t so, float scale, float* scratch) {
  float* kt = scratch;               // dh x lk
  float* vh = kt + dh * lk;          // lk x dh
  float* qh = vh + lk * dh;          // kQueryBlock x dh
  float* s = qh + kQueryBlock * dh;  // kQueryBlock x lk
  float* oh = s + kQueryBlock * lk;  // kQueryBlock x dh
  for (int64_t j = 0; j < lk; ++j)
    for (int64_t c = 0; c < dh; ++c) {
      kt[c * lk + j] = k[j * sk + c];
      vh[j * dh + c] = v[j * sv + c];
    }
  for (int64_t i0 = 0; i0 < lq; i0 += kQueryBlock) {
    const int64_t rows = std::min(kQueryBlock, lq - i0);
    for (int64_t r = 0; r < rows; ++r)
      for (int64_t c = 0; c < dh; ++c) qh[r * dh + c] = q[(i0 + r) * sq + c] * scale;
    gemmRowMajor(qh, kt, s, rows, dh, lk);
    softmaxRows(s, rows, lk);
    gemmRowMajor(s, vh, oh, rows, lk, dh);
    for (int64_t r = 0; r < rows; ++r)
      std::copy(oh + r * dh, oh + (r + 1) * dh, out + (i0 + r) * so);
  }
}
INVD_PER_ISA_DISPATCH(attendHead,
                      (const float* q, const float* k, const float* v, float* out, int64_t lq,
                       int64_t lk, int64_t dh, int64_t sq, int64_t sk, int64_t sv, int64_t so,
                       float scale, float* scratch),
                      (q, k, v, out, lq, lk, dh, sq, sk, sv, so, scale, scratch))

}  // namespace

// c (m x n) = a (m x k) b (k x n), all row-major and dense. Blocks of 4 rows x 16 columns sit in
// registers while p runs over up to kGemmMaxInner of k at a time (a longer k resumes each block
// from what c holds), so that each load of b feeds four multiply-adds. The last columns (n not a
// multiple of 16) go through a zero-padded copy of b, and missing rows read zeros, so that every
// block runs the same vectorised loop. Each output sums its k products in order of p.
INVD_ISA_BODY void gemmRowMajorBody(const float* __restrict a, const float* __restrict b,
                                    float* __restrict c, int64_t m, int64_t k, int64_t n) {
  constexpr int64_t kRows = 4, kCols = 16;
  static const float zeros[kGemmMaxInner] = {};
  float panel[kGemmMaxInner * kCols];
  for (int64_t j0 = 0; j0 < n; j0 += kCols) {
    const int64_t cols = std::min(kCols, n - j0);
    for (int64_t p0 = 0; p0 < k; p0 += kGemmMaxInner) {
      const int64_t depth = std::min(kGemmMaxInner, k - p0);
      const float* panel_b = b + p0 * n + j0;
      int64_t stride = n;
      if (cols < kCols) {
        for (int64_t p = 0; p < depth; ++p) {
          const float* row = b + (p0 + p) * n + j0;
          std::copy(row, row + cols, panel + p * kCols);
          std::fill(panel + p * kCols + cols, panel + (p + 1) * kCols, 0.0f);
        }
        panel_b = panel;
        stride = kCols;
      }
      for (int64_t i = 0; i < m; i += kRows) {
        const int64_t rows = std::min(kRows, m - i);
        const float* a0 = a + i * k + p0;
        const float* a1 = rows > 1 ? a0 + k : zeros;
        const float* a2 = rows > 2 ? a0 + 2 * k : zeros;
        const float* a3 = rows > 3 ? a0 + 3 * k : zeros;
        // acc stays in registers only where every index into it is a constant: a block short of
        // rows or columns goes through `edge`. (std::copy here became `rep movsq` and kept acc
        // in memory: a quarter of this function's time at k = 32.)
        const bool whole = rows == kRows && cols == kCols;
        float acc[kRows][kCols] = {};
        if (p0 > 0 && whole) {
          for (int64_t r = 0; r < kRows; ++r)
            for (int64_t j = 0; j < kCols; ++j) acc[r][j] = c[(i + r) * n + j0 + j];
        } else if (p0 > 0) {
          float edge[kRows][kCols] = {};
          for (int64_t r = 0; r < rows; ++r)
            for (int64_t j = 0; j < cols; ++j) edge[r][j] = c[(i + r) * n + j0 + j];
          for (int64_t r = 0; r < kRows; ++r)
            for (int64_t j = 0; j < kCols; ++j) acc[r][j] = edge[r][j];
        }
        for (int64_t p = 0; p < depth; ++p) {
          const float* bp = panel_b + p * stride;
          const float x0 = a0[p], x1 = a1[p], x2 = a2[p], x3 = a3[p];
          for (int64_t j = 0; j < kCols; ++j) {
            acc[0][j] += x0 * bp[j];
            acc[1][j] += x1 * bp[j];
            acc[2][j] += x2 * bp[j];
            acc[3][j] += x3 * bp[j];
          }
        }
        if (whole) {
          for (int64_t r = 0; r < kRows; ++r)
            for (int64_t j = 0; j < kCols; ++j) c[(i + r) * n + j0 + j] = acc[r][j];
        } else {
          float edge[kRows][kCols];
          for (int64_t r = 0; r < kRows; ++r)
            for (int64_t j = 0; j < kCols; ++j) edge[r][j] = acc[r][j];
          for (int64_t r = 0; r < rows; ++r)
            for (int64_t j = 0; j < cols; ++j) c[(i + r) * n + j0 + j] = edge[r][j];
        }
      }
    }
  }
}
INVD_PER_ISA_DISPATCH(gemmRowMajor,
                      (const float* __restrict a, const float* __restrict b, float* __restrict c,
                       int64_t m, int64_t k, int64_t n),
                      (a, b, c, m, k, n))

bool usesFusedAttention(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& v) {
  if (torch::GradMode::is_enabled()) return false;
  for (const auto* t : {&q, &k, &v})
    if (t->dim() != 3 || t->scalar_type() != torch::kFloat || !t->device().is_cpu()) return false;
  return q.size(0) == k.size(0) && k.sizes() == v.sizes() && q.size(2) == k.size(2) &&
         k.size(1) > 0 && k.size(1) <= kMaxFusedKeys;
}

torch::Tensor fusedAttention(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& v,
                             int64_t heads, double scale, const torch::Tensor& out_to) {
  TORCH_CHECK(usesFusedAttention(q, k, v),
              "fusedAttention: q (N, Lq, d), k and v (N, Lk, d), float32 CPU, no autograd");
  const int64_t n = q.size(0), lq = q.size(1), lk = k.size(1), d = q.size(2);
  TORCH_CHECK(heads > 0 && d % heads == 0 && d / heads <= kMaxInner, "fusedAttention: d ", d,
              " is not a multiple of ", heads, " heads of at most ", kMaxInner, " columns");
  RECORD_FUNCTION(kFusedAttentionProfileName, std::vector<c10::IValue>({q, k, v}));
  auto unit = [](const torch::Tensor& t) { return t.stride(2) == 1 ? t : t.contiguous(); };
  const auto qc = unit(q), kc = unit(k), vc = unit(v);
  TORCH_CHECK(
      !out_to.defined() || (out_to.sizes() == q.sizes() && out_to.scalar_type() == torch::kFloat &&
                            out_to.device().is_cpu() && out_to.stride(2) == 1),
      "fusedAttention: out must be (N, Lq, d) float32 with unit stride along d");
  auto out = out_to.defined() ? out_to : torch::empty({n, lq, d}, q.options());
  const int64_t dh = d / heads;
  const float* pq = qc.data_ptr<float>();
  const float* pk = kc.data_ptr<float>();
  const float* pv = vc.data_ptr<float>();
  float* po = out.data_ptr<float>();
  const float s = float(scale);
  // Tasks are (matrix, head) pairs; about 32k multiply-adds each at least.
  const int64_t grain = std::max<int64_t>(1, 32768 / std::max<int64_t>(2 * lq * lk * dh, 1));
  at::parallel_for(0, n * heads, grain, [&](int64_t begin, int64_t end) {
    std::vector<float> scratch(size_t(headScratch(lk, dh)));
    for (int64_t t = begin; t < end; ++t) {
      const int64_t m = t / heads, h = t % heads;
      attendHead(pq + m * qc.stride(0) + h * dh, pk + m * kc.stride(0) + h * dh,
                 pv + m * vc.stride(0) + h * dh, po + m * out.stride(0) + h * dh, lq, lk, dh,
                 qc.stride(1), kc.stride(1), vc.stride(1), out.stride(1), s, scratch.data());
    }
  });
  return out;
}

int parallelForThreads(int64_t tasks) {
  std::mutex mutex;
  std::set<std::thread::id> seen;
  at::parallel_for(0, tasks, 1, [&](int64_t, int64_t) {
    std::lock_guard<std::mutex> lock(mutex);
    seen.insert(std::this_thread::get_id());
  });
  return int(seen.size());
}

bool usesSmallMatmul(const torch::Tensor& a, const torch::Tensor& b) {
  if (a.dim() < 3 || a.dim() != b.dim()) return false;
  if (torch::GradMode::is_enabled()) return false;  // batchedMatmul's custom function then
  if (a.scalar_type() != torch::kFloat || b.scalar_type() != torch::kFloat) return false;
  if (!a.device().is_cpu() || !b.device().is_cpu()) return false;
  for (int64_t d = 0; d + 2 < a.dim(); ++d)
    if (a.size(d) != b.size(d)) return false;
  const int64_t m = a.size(-2), k = a.size(-1), n = b.size(-1);
  if (b.size(-2) != k) return false;
  const int64_t count = a.numel() / std::max<int64_t>(m * k, 1);
  return count >= kMinMatrices && m * k * n <= kMaxMacs && k <= kMaxInner && n <= kMaxCols;
}

namespace {

// The product for training: the forward and both gradients (dA = dC b^T, dB = a^T dC) through
// batchedMatmul, which runs with autograd off inside a custom function and so takes its own
// loop wherever each product's shapes fit it.
struct SmallMatmulFunction : public torch::autograd::Function<SmallMatmulFunction> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& a,
                               const torch::Tensor& b) {
    ctx->save_for_backward({a, b});
    return batchedMatmul(a, b);
  }
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor g = grads[0].contiguous();
    return {batchedMatmul(g, saved[1].transpose(-2, -1)),
            batchedMatmul(saved[0].transpose(-2, -1), g)};
  }
};

}  // namespace

torch::Tensor batchedMatmul(const torch::Tensor& a, const torch::Tensor& b) {
  if (torch::GradMode::is_enabled()) {
    const bool fits = [&] {
      torch::NoGradGuard shapes_only;
      return usesSmallMatmul(a, b);
    }();
    return fits ? SmallMatmulFunction::apply(a, b) : torch::matmul(a, b);
  }
  if (!usesSmallMatmul(a, b)) return torch::matmul(a, b);
  RECORD_FUNCTION(kSmallMatmulProfileName, std::vector<c10::IValue>({a, b}));  // for the profiler
  const int64_t m = a.size(-2), k = a.size(-1), n = b.size(-1);
  const auto ac = a.contiguous(), bc = b.contiguous();
  std::vector<int64_t> shape(a.sizes().begin(), a.sizes().end());
  shape.back() = n;
  auto out = torch::empty(shape, a.options());
  const int64_t count = a.numel() / std::max<int64_t>(m * k, 1);
  const float* pa = ac.data_ptr<float>();
  const float* pb = bc.data_ptr<float>();
  float* po = out.data_ptr<float>();
  // About 16k multiply-adds per task, so that small problems stay on one thread.
  const int64_t grain = std::max<int64_t>(1, 16384 / std::max<int64_t>(m * k * n, 1));
  at::parallel_for(0, count, grain, [&](int64_t begin, int64_t end) {
    for (int64_t i = begin; i < end; ++i)
      gemmRowMajor(pa + i * m * k, pb + i * k * n, po + i * m * n, m, k, n);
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
