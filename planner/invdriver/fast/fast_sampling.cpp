#include "planner/invdriver/fast/fast_sampling.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/invdriver/fast/per_isa.h"

namespace invd {
namespace {

// acc[0..c) += weight * the bilinear sample of value (h, w, c), channels last with pixels
// pixel_stride floats apart, at grid point (gx, gy) in [-1, 1], with grid_sampler's conventions
// (align_corners false, zeros outside).
inline void addBilinear(const float* value, int64_t h, int64_t w, int64_t c, float gx, float gy,
                        float weight, float* acc, int64_t pixel_stride) {
  // grid_sampler's source index with align_corners false: ((g + 1) * size - 1) / 2.
  const float x = ((gx + 1.0f) * float(w) - 1.0f) * 0.5f;
  const float y = ((gy + 1.0f) * float(h) - 1.0f) * 0.5f;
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
      const float* v = value + (yi * w + xi) * pixel_stride;
      for (int64_t ch = 0; ch < c; ++ch) acc[ch] += cw * v[ch];
    }
  }
}

// Rows [begin, end) of liftToQueries (its loop, compiled per instruction set).
INVD_ISA_BODY void liftRowsBody(const float* pv, const float* pg, const float* pw, float* po,
                                int64_t begin, int64_t end, int64_t q, int64_t views, int64_t z,
                                int64_t h, int64_t w, int64_t c) {
  for (int64_t i = begin; i < end; ++i) {
    const int64_t bi = i / q, j = i % q;
    float* acc = po + i * c;
    std::fill(acc, acc + c, 0.0f);
    for (int64_t s = 0; s < views; ++s) {
      const int64_t m = bi * views + s;
      for (int64_t p = 0; p < z; ++p) {
        const float weight = pw[(i * views + s) * z + p];
        if (weight == 0.0f) continue;
        const float* g = pg + ((m * q + j) * z + p) * 2;
        addBilinear(pv + m * h * w * c, h, w, c, g[0], g[1], weight, acc, c);
      }
    }
  }
}
INVD_PER_ISA_DISPATCH(liftRows,
                      (const float* pv, const float* pg, const float* pw, float* po, int64_t begin,
                       int64_t end, int64_t q, int64_t views, int64_t z, int64_t h, int64_t w,
                       int64_t c),
                      (pv, pg, pw, po, begin, end, q, views, z, h, w, c))

// Rows [begin, end) of sampleAroundReferences (its loop, compiled per instruction set); weight
// holds k floats.
INVD_ISA_BODY void sampleRowsBody(const float* pv, const float* po, const float* pl,
                                  const float* pr, float* pout, int64_t begin, int64_t end,
                                  int64_t n, int64_t heads, int64_t k, int64_t h, int64_t w,
                                  int64_t c, float* weight) {
  const int64_t dh = c / heads;
  const float sx = 1.0f / float(w), sy = 1.0f / float(h);
  for (int64_t i = begin; i < end; ++i) {
    const float* off = po + i * heads * k * 2;
    const float* logit = pl + i * heads * k;
    const float* ref = pr + i * 2;
    const float* map = pv + (i / n) * h * w * c;
    float* acc = pout + i * c;
    std::fill(acc, acc + c, 0.0f);
    for (int64_t head = 0; head < heads; ++head) {
      const float* l = logit + head * k;
      const float top = *std::max_element(l, l + k);
      float total = 0.0f;
      for (int64_t p = 0; p < k; ++p) total += weight[p] = std::exp(l[p] - top);
      for (int64_t p = 0; p < k; ++p) {
        const float* o = off + (head * k + p) * 2;
        // The reference moved by the offset in cells, as grid_sampler coordinates.
        const float gx = (ref[0] + o[0] * sx) * 2.0f - 1.0f;
        const float gy = (ref[1] + o[1] * sy) * 2.0f - 1.0f;
        addBilinear(map + head * dh, h, w, dh, gx, gy, weight[p] / total, acc + head * dh, c);
      }
    }
  }
}
INVD_PER_ISA_DISPATCH(sampleRows,
                      (const float* pv, const float* po, const float* pl, const float* pr,
                       float* pout, int64_t begin, int64_t end, int64_t n, int64_t heads, int64_t k,
                       int64_t h, int64_t w, int64_t c, float* weight),
                      (pv, po, pl, pr, pout, begin, end, n, heads, k, h, w, c, weight))

}  // namespace

torch::Tensor liftToQueries(const torch::Tensor& value, const torch::Tensor& grid,
                            const torch::Tensor& weights) {
  TORCH_CHECK(value.dim() == 4 && grid.dim() == 4 && grid.size(3) == 2 && weights.dim() == 4,
              "liftToQueries: value (B*S, H, W, C), grid (B*S, Q, Z, 2), weights (B, Q, S, Z)");
  const int64_t b = weights.size(0), q = weights.size(1), views = weights.size(2),
                z = weights.size(3);
  const int64_t h = value.size(1), w = value.size(2), c = value.size(3);
  TORCH_CHECK(value.size(0) == b * views && grid.size(0) == b * views && grid.size(1) == q &&
                  grid.size(2) == z,
              "liftToQueries: the sizes of value, grid and weights disagree");
  TORCH_CHECK(!torch::GradMode::is_enabled(), "liftToQueries: no autograd");
  const auto vc = value.to(torch::kFloat).contiguous();
  const auto gc = grid.to(torch::kFloat).contiguous(), wc = weights.to(torch::kFloat).contiguous();
  auto out = torch::empty({b, q, c}, value.options().dtype(torch::kFloat));
  const float* pv = vc.data_ptr<float>();
  const float* pg = gc.data_ptr<float>();
  const float* pw = wc.data_ptr<float>();
  float* po = out.data_ptr<float>();
  at::parallel_for(0, b * q, 32, [&](int64_t begin, int64_t end) {
    liftRows(pv, pg, pw, po, begin, end, q, views, z, h, w, c);
  });
  return out;
}

torch::Tensor sampleAroundReferences(const torch::Tensor& value, const torch::Tensor& offsets,
                                     const torch::Tensor& logits, const torch::Tensor& reference,
                                     int64_t heads) {
  TORCH_CHECK(value.dim() == 4 && offsets.dim() == 3 && logits.dim() == 3 && reference.dim() == 3,
              "sampleAroundReferences: value (B, H, W, C), offsets (B, N, heads*K*2), logits (B, "
              "N, heads*K), reference (B, N, 2)");
  const int64_t b = value.size(0), h = value.size(1), w = value.size(2), c = value.size(3);
  const int64_t n = logits.size(1), k = logits.size(2) / std::max<int64_t>(heads, 1);
  TORCH_CHECK(heads > 0 && c % heads == 0 && logits.size(2) == heads * k && k > 0 &&
                  offsets.size(0) == b && offsets.size(1) == n &&
                  offsets.size(2) == 2 * heads * k && logits.size(0) == b &&
                  reference.size(0) == b && reference.size(1) == n && reference.size(2) == 2,
              "sampleAroundReferences: the sizes of value, offsets, logits and reference disagree");
  TORCH_CHECK(!torch::GradMode::is_enabled(), "sampleAroundReferences: no autograd");
  const auto vc = value.to(torch::kFloat).contiguous();
  const auto oc = offsets.to(torch::kFloat).contiguous(),
             lc = logits.to(torch::kFloat).contiguous();
  const auto rc = reference.to(torch::kFloat).contiguous();
  auto out = torch::empty({b, n, c}, value.options().dtype(torch::kFloat));
  const float* pv = vc.data_ptr<float>();
  const float* po = oc.data_ptr<float>();
  const float* pl = lc.data_ptr<float>();
  const float* pr = rc.data_ptr<float>();
  float* pout = out.data_ptr<float>();
  at::parallel_for(0, b * n, 64, [&](int64_t begin, int64_t end) {
    std::vector<float> weight(static_cast<size_t>(k));
    sampleRows(pv, po, pl, pr, pout, begin, end, n, heads, k, h, w, c, weight.data());
  });
  return out;
}

}  // namespace invd
