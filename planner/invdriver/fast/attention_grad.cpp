// attentionWithGradients (attention_grad.h): per (matrix, head), blocks of query rows whose
// scores live in a scratch buffer; the products are small_gemm.h's.
#include "planner/invdriver/fast/attention_grad.h"

#include <ATen/Parallel.h>
#include <ATen/record_function.h>
#include <torch/csrc/autograd/custom_function.h>

#include <vector>

#include "planner/invdriver/fast/per_isa.h"
#include "planner/invdriver/fast/small_gemm.h"

namespace invd {
namespace {

constexpr int64_t kRows = 32;  // query rows per block
constexpr int64_t kMaxKeys = kAttentionMaxKeys;

struct Shape {
  int64_t lq, lk, dh;
};

// a (rows x cols) -> t (cols x rows).
INVD_ISA_BODY void transposeInto(const float* a, float* t, int64_t rows, int64_t cols) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t c = 0; c < cols; ++c) t[c * rows + r] = a[r * cols + c];
}

// s (rows x lk) = q k^T (+ mask): the block's scores.
INVD_ISA_BODY void blockScores(const float* q, const float* kt, const float* mask, float* s,
                               int64_t rows, const Shape& n) {
  gemmRowMajor(q, kt, s, rows, n.dh, n.lk);
  if (mask)
    for (int64_t r = 0; r < rows; ++r)
      for (int64_t j = 0; j < n.lk; ++j) s[r * n.lk + j] += mask[j];
}

// One matrix's forward: out, and each row's maximum and 1 / sum of exponentials (two floats per
// row, kept apart: in one log-sum-exp, a masked row's -1e9 would swallow the log of its sum).
INVD_ISA_BODY void attendForwardBody(const float* q, const float* k, const float* v,
                                     const float* mask, float* out, float* stats, Shape n,
                                     float* scratch) {
  float* kt = scratch;          // dh x lk
  float* s = kt + n.dh * n.lk;  // kRows x lk
  transposeInto(k, kt, n.lk, n.dh);
  for (int64_t i0 = 0; i0 < n.lq; i0 += kRows) {
    const int64_t rows = std::min(kRows, n.lq - i0);
    blockScores(q + i0 * n.dh, kt, mask, s, rows, n);
    for (int64_t r = 0; r < rows; ++r) {
      float* row = s + r * n.lk;
      const float top = maxOf(row, n.lk);
      float sum = 0;
      for (int64_t j = 0; j < n.lk; ++j) sum += (row[j] = expNonPositive(row[j] - top));
      const float inv = 1.0f / sum;
      for (int64_t j = 0; j < n.lk; ++j) row[j] *= inv;
      stats[2 * (i0 + r)] = top;
      stats[2 * (i0 + r) + 1] = inv;
    }
    gemmRowMajor(s, v, out + i0 * n.dh, rows, n.lk, n.dh);
  }
}
INVD_PER_ISA_DISPATCH(attendForward,
                      (const float* q, const float* k, const float* v, const float* mask,
                       float* out, float* stats, Shape n, float* scratch),
                      (q, k, v, mask, out, stats, n, scratch))

// One matrix's backward: dq written, dk and dv written (summed over blocks, transposed, in the
// scratch, so that their products are wide: dV^T += dO^T P and dK^T += Q^T dS).
INVD_ISA_BODY void attendBackwardBody(const float* q, const float* k, const float* v,
                                      const float* mask, const float* out, const float* dout,
                                      const float* stats, float* dq, float* dk, float* dv, Shape n,
                                      float* scratch) {
  const int64_t wide = n.dh * n.lk;
  float* kt = scratch;           // dh x lk
  float* vt = kt + wide;         // dh x lk
  float* dkt = vt + wide;        // dh x lk: dk^T
  float* dvt = dkt + wide;       // dh x lk: dv^T
  float* part = dvt + wide;      // dh x lk: one block's share of dk^T or dv^T
  float* p = part + wide;        // kRows x lk: probabilities
  float* ds = p + kRows * n.lk;  // kRows x lk: dP, then dS
  float* t = ds + kRows * n.lk;  // dh x kRows: the block's dO or q, transposed
  transposeInto(k, kt, n.lk, n.dh);
  transposeInto(v, vt, n.lk, n.dh);
  std::fill(dkt, dkt + wide, 0.0f);
  std::fill(dvt, dvt + wide, 0.0f);
  for (int64_t i0 = 0; i0 < n.lq; i0 += kRows) {
    const int64_t rows = std::min(kRows, n.lq - i0);
    const float* qb = q + i0 * n.dh;
    const float* gb = dout + i0 * n.dh;
    blockScores(qb, kt, mask, p, rows, n);
    gemmRowMajor(gb, vt, ds, rows, n.dh, n.lk);  // dP = dO V^T
    for (int64_t r = 0; r < rows; ++r) {
      float delta = 0;  // dO . O, the softmax's row term
      for (int64_t c = 0; c < n.dh; ++c) delta += gb[r * n.dh + c] * out[(i0 + r) * n.dh + c];
      float* pr = p + r * n.lk;
      float* dr = ds + r * n.lk;
      const float top = stats[2 * (i0 + r)], inv = stats[2 * (i0 + r) + 1];
      for (int64_t j = 0; j < n.lk; ++j) {
        pr[j] = expNonPositive(pr[j] - top) * inv;
        dr[j] = pr[j] * (dr[j] - delta);
      }
    }
    gemmRowMajor(ds, k, dq + i0 * n.dh, rows, n.lk, n.dh);  // dQ = dS K
    transposeInto(gb, t, rows, n.dh);                       // dV^T += dO^T P
    gemmRowMajor(t, p, part, n.dh, rows, n.lk);
    for (int64_t i = 0; i < wide; ++i) dvt[i] += part[i];
    transposeInto(qb, t, rows, n.dh);  // dK^T += Q^T dS
    gemmRowMajor(t, ds, part, n.dh, rows, n.lk);
    for (int64_t i = 0; i < wide; ++i) dkt[i] += part[i];
  }
  transposeInto(dkt, dk, n.dh, n.lk);
  transposeInto(dvt, dv, n.dh, n.lk);
}
INVD_PER_ISA_DISPATCH(attendBackward,
                      (const float* q, const float* k, const float* v, const float* mask,
                       const float* out, const float* dout, const float* stats, float* dq,
                       float* dk, float* dv, Shape n, float* scratch),
                      (q, k, v, mask, out, dout, stats, dq, dk, dv, n, scratch))

Shape shapeOf(const torch::Tensor& q, const torch::Tensor& k) {
  return {q.size(1), k.size(1), q.size(2)};
}

// Matrices per task: about 32k multiply-adds each at least.
int64_t grainOf(const Shape& n) {
  return std::max<int64_t>(1, 32768 / std::max<int64_t>(2 * n.lq * n.lk * n.dh, 1));
}

// The mask reaches the autograd function as a (0)-sized tensor when there is none: an undefined
// input is not allowed there.
bool hasMask(const torch::Tensor& mask) { return mask.defined() && mask.numel() > 0; }

const float* maskRow(const torch::Tensor& mask, int64_t g, int64_t per_row) {
  return hasMask(mask) ? mask.data_ptr<float>() + (g / per_row) * mask.size(1) : nullptr;
}

struct AttentionFunction : public torch::autograd::Function<AttentionFunction> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& q_in,
                               const torch::Tensor& k_in, const torch::Tensor& v_in,
                               const torch::Tensor& mask_in) {
    RECORD_FUNCTION(kAttentionForwardProfileName, std::vector<c10::IValue>({q_in, k_in, v_in}));
    const auto q = q_in.contiguous(), k = k_in.contiguous(), v = v_in.contiguous();
    const auto mask = mask_in.contiguous();
    const int64_t g = q.size(0), per_row = hasMask(mask) ? g / mask.size(0) : 1;
    const Shape n = shapeOf(q, k);
    auto out = torch::empty_like(q);
    auto stats = torch::empty({g, n.lq, 2}, q.options());
    const float *pq = q.data_ptr<float>(), *pk = k.data_ptr<float>(), *pv = v.data_ptr<float>();
    float *po = out.data_ptr<float>(), *ps = stats.data_ptr<float>();
    at::parallel_for(0, g, grainOf(n), [&](int64_t begin, int64_t end) {
      std::vector<float> scratch(size_t(n.dh * n.lk + kRows * n.lk));
      for (int64_t i = begin; i < end; ++i)
        attendForward(pq + i * n.lq * n.dh, pk + i * n.lk * n.dh, pv + i * n.lk * n.dh,
                      maskRow(mask, i, per_row), po + i * n.lq * n.dh, ps + i * 2 * n.lq, n,
                      scratch.data());
    });
    ctx->save_for_backward({q, k, v, out, stats, mask});
    return out;
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    RECORD_FUNCTION(kAttentionBackwardProfileName, std::vector<c10::IValue>());
    const auto saved = ctx->get_saved_variables();
    const auto &q = saved[0], &k = saved[1], &v = saved[2], &out = saved[3], &stats = saved[4];
    const auto& mask = saved[5];
    const auto dout = grads[0].contiguous();
    const int64_t g = q.size(0), per_row = hasMask(mask) ? g / mask.size(0) : 1;
    const Shape n = shapeOf(q, k);
    auto dq = torch::empty_like(q), dk = torch::empty_like(k), dv = torch::empty_like(v);
    at::parallel_for(0, g, grainOf(n), [&](int64_t begin, int64_t end) {
      std::vector<float> scratch(size_t(5 * n.dh * n.lk + 2 * kRows * n.lk + n.dh * kRows));
      for (int64_t i = begin; i < end; ++i) {
        const int64_t qo = i * n.lq * n.dh, ko = i * n.lk * n.dh;
        attendBackward(q.data_ptr<float>() + qo, k.data_ptr<float>() + ko, v.data_ptr<float>() + ko,
                       maskRow(mask, i, per_row), out.data_ptr<float>() + qo,
                       dout.data_ptr<float>() + qo, stats.data_ptr<float>() + i * 2 * n.lq,
                       dq.data_ptr<float>() + qo, dk.data_ptr<float>() + ko,
                       dv.data_ptr<float>() + ko, n, scratch.data());
      }
    });
    return {dq, dk, dv, torch::Tensor()};
  }
};

}  // namespace

bool usesAttentionWithGradients(const torch::Tensor& q, const torch::Tensor& k,
                                const torch::Tensor& v, const torch::Tensor& key_mask) {
  for (const auto* t : {&q, &k, &v})
    if (t->dim() != 3 || t->scalar_type() != torch::kFloat || !t->device().is_cpu()) return false;
  if (!(q.size(0) == k.size(0) && k.sizes() == v.sizes() && q.size(2) == k.size(2) &&
        k.size(1) > 0 && k.size(1) <= kMaxKeys && q.size(2) <= kGemmMaxInner && q.size(1) > 0))
    return false;
  if (!key_mask.defined()) return true;
  return key_mask.dim() == 2 && key_mask.scalar_type() == torch::kFloat &&
         key_mask.device().is_cpu() && key_mask.size(1) == k.size(1) && key_mask.size(0) > 0 &&
         q.size(0) % key_mask.size(0) == 0;
}

torch::Tensor attentionWithGradients(const torch::Tensor& q, const torch::Tensor& k,
                                     const torch::Tensor& v, const torch::Tensor& key_mask) {
  TORCH_CHECK(usesAttentionWithGradients(q, k, v, key_mask),
              "attentionWithGradients: q (G, Lq, dh), k and v (G, Lk, dh) float32 CPU with Lk <= ",
              kMaxKeys, ", dh <= ", kGemmMaxInner, ", key_mask (M, Lk) with M dividing G");
  return AttentionFunction::apply(
      q, k, v, key_mask.defined() ? key_mask.detach() : torch::empty({0}, q.options()));
}

}  // namespace invd
