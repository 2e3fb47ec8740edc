#include "planner/invdriver/fast/fast_norm.h"

#include <ATen/Parallel.h>
#include <ATen/record_function.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/invdriver/fast/per_isa.h"

namespace invd {
namespace {

// Per channel, the sum and the sum of squares of x (pixels x c, channels last), in double.
INVD_ISA_BODY void channelSumsBody(const float* __restrict x, int64_t pixels, int64_t c,
                                   double* __restrict sum, double* __restrict squares) {
  std::fill(sum, sum + c, 0.0);
  std::fill(squares, squares + c, 0.0);
  for (int64_t p = 0; p < pixels; ++p)
    for (int64_t ch = 0; ch < c; ++ch) {
      const double v = x[p * c + ch];
      sum[ch] += v;
      squares[ch] += v * v;
    }
}
INVD_PER_ISA_DISPATCH(channelSums,
                      (const float* __restrict x, int64_t pixels, int64_t c, double* __restrict sum,
                       double* __restrict squares),
                      (x, pixels, c, sum, squares))

// out = max(x * scale + shift (+ residual), 0) per channel, pixels x c channels last.
INVD_ISA_BODY void scaleShiftReluBody(const float* __restrict x, const float* __restrict residual,
                                      float* __restrict out, int64_t pixels, int64_t c,
                                      const float* __restrict scale,
                                      const float* __restrict shift) {
  if (residual) {
    for (int64_t p = 0; p < pixels; ++p)
      for (int64_t ch = 0; ch < c; ++ch)
        out[p * c + ch] =
            std::max(x[p * c + ch] * scale[ch] + shift[ch] + residual[p * c + ch], 0.0f);
  } else {
    for (int64_t p = 0; p < pixels; ++p)
      for (int64_t ch = 0; ch < c; ++ch)
        out[p * c + ch] = std::max(x[p * c + ch] * scale[ch] + shift[ch], 0.0f);
  }
}
INVD_PER_ISA_DISPATCH(scaleShiftRelu,
                      (const float* __restrict x, const float* __restrict residual,
                       float* __restrict out, int64_t pixels, int64_t c,
                       const float* __restrict scale, const float* __restrict shift),
                      (x, residual, out, pixels, c, scale, shift))

constexpr int64_t kMaxLayerNormWidth = 1024;

constexpr int64_t kLanes = 16;

// The sum of n floats in kLanes partial sums, so that the loop vectorises without reassociation.
inline float laneSum(const float* __restrict v, int64_t n) {
  float part[kLanes] = {};
  int64_t j = 0;
  for (; j + kLanes <= n; j += kLanes)
    for (int64_t l = 0; l < kLanes; ++l) part[l] += v[j + l];
  float sum = 0.0f;
  for (; j < n; ++j) sum += v[j];
  for (float p : part) sum += p;
  return sum;
}

// rows x d: out = (x + y - mean) * rstd * weight + bias per row (weight, bias may be null);
// scratch holds d floats.
INVD_ISA_BODY void addNormRowsBody(const float* __restrict x, const float* __restrict y,
                                   float* __restrict out, int64_t rows, int64_t d,
                                   const float* __restrict weight, const float* __restrict bias,
                                   float eps, float* __restrict scratch) {
  for (int64_t r = 0; r < rows; ++r, x += d, y += d, out += d) {
    for (int64_t j = 0; j < d; ++j) out[j] = x[j] + y[j];
    const float mean = laneSum(out, d) / float(d);
    for (int64_t j = 0; j < d; ++j) scratch[j] = (out[j] - mean) * (out[j] - mean);
    const float rstd = 1.0f / std::sqrt(laneSum(scratch, d) / float(d) + eps);
    for (int64_t j = 0; j < d; ++j) {
      const float v = (out[j] - mean) * rstd;
      out[j] = (weight ? v * weight[j] : v) + (bias ? bias[j] : 0.0f);
    }
  }
}
INVD_PER_ISA_DISPATCH(addNormRows,
                      (const float* __restrict x, const float* __restrict y, float* __restrict out,
                       int64_t rows, int64_t d, const float* __restrict weight,
                       const float* __restrict bias, float eps, float* __restrict scratch),
                      (x, y, out, rows, d, weight, bias, eps, scratch))

}  // namespace

bool usesFusedLayerNorm(const torch::Tensor& x, const torch::Tensor& y) {
  if (torch::GradMode::is_enabled() || x.dim() < 1) return false;
  for (const auto* t : {&x, &y})
    if (t->scalar_type() != torch::kFloat || !t->device().is_cpu() || !t->is_contiguous())
      return false;
  return x.sizes() == y.sizes() && x.size(-1) >= 1 && x.size(-1) <= kMaxLayerNormWidth;
}

torch::Tensor residualLayerNorm(const torch::Tensor& x, const torch::Tensor& y,
                                const torch::Tensor& weight, const torch::Tensor& bias,
                                double eps) {
  const int64_t d = x.dim() > 0 ? x.size(-1) : 0;
  const auto affine_ok = [d](const torch::Tensor& t) {
    return !t.defined() || (t.scalar_type() == torch::kFloat && t.numel() == d);
  };
  if (!usesFusedLayerNorm(x, y) || !affine_ok(weight) || !affine_ok(bias))
    return torch::layer_norm(x + y, {d}, weight, bias, eps);
  RECORD_FUNCTION(kResidualLayerNormProfileName, std::vector<c10::IValue>({x, y}));
  auto out = torch::empty_like(x);
  const auto w = weight.defined() ? weight.contiguous() : weight;
  const auto b = bias.defined() ? bias.contiguous() : bias;
  const float* px = x.data_ptr<float>();
  const float* py = y.data_ptr<float>();
  const float* pw = w.defined() ? w.data_ptr<float>() : nullptr;
  const float* pb = b.defined() ? b.data_ptr<float>() : nullptr;
  float* po = out.data_ptr<float>();
  const int64_t rows = x.numel() / d;
  // About 16k floats per task, so that small inputs stay on one thread.
  const int64_t grain = std::max<int64_t>(1, 16384 / d);
  at::parallel_for(0, rows, grain, [&](int64_t begin, int64_t end) {
    std::vector<float> scratch(static_cast<size_t>(d));
    addNormRows(px + begin * d, py + begin * d, po + begin * d, end - begin, d, pw, pb, float(eps),
                scratch.data());
  });
  return out;
}

torch::Tensor residualLayerNorm(const torch::Tensor& x, const torch::Tensor& y,
                                const torch::nn::LayerNormImpl& norm) {
  const auto& shape = norm.options.normalized_shape();
  if (shape.size() != 1 || !usesFusedLayerNorm(x, y) || x.size(-1) != shape[0])
    return torch::layer_norm(x + y, shape, norm.weight, norm.bias, norm.options.eps());
  return residualLayerNorm(x, y, norm.weight, norm.bias, norm.options.eps());
}

bool usesFusedGroupNorm(const torch::Tensor& x, const torch::Tensor& residual) {
  if (torch::GradMode::is_enabled() || x.dim() != 4 || x.scalar_type() != torch::kFloat ||
      !x.device().is_cpu() || !x.is_contiguous(torch::MemoryFormat::ChannelsLast))
    return false;
  return !residual.defined() ||
         (residual.sizes() == x.sizes() && residual.scalar_type() == torch::kFloat &&
          residual.device().is_cpu() && residual.is_contiguous(torch::MemoryFormat::ChannelsLast));
}

torch::Tensor groupNormRelu(const torch::Tensor& x, int64_t groups, const torch::Tensor& weight,
                            const torch::Tensor& bias, double eps, const torch::Tensor& residual) {
  if (!usesFusedGroupNorm(x, residual)) {
    auto y = torch::group_norm(x, groups, weight, bias, eps);
    return torch::relu(residual.defined() ? residual + y : y);
  }
  const int64_t n = x.size(0), c = x.size(1), pixels = x.size(2) * x.size(3);
  TORCH_CHECK(groups > 0 && c % groups == 0, "groupNormRelu: ", c, " channels, ", groups,
              " groups");
  const int64_t per_group = c / groups;
  auto out = torch::empty_like(x);  // channels last, like x
  const float* px = x.data_ptr<float>();
  const float* pr = residual.defined() ? residual.data_ptr<float>() : nullptr;
  const auto gamma = weight.defined() ? weight.to(torch::kFloat).contiguous() : torch::Tensor();
  const auto beta = bias.defined() ? bias.to(torch::kFloat).contiguous() : torch::Tensor();
  const float* pg = gamma.defined() ? gamma.data_ptr<float>() : nullptr;
  const float* pb = beta.defined() ? beta.data_ptr<float>() : nullptr;
  float* po = out.data_ptr<float>();
  at::parallel_for(0, n, 1, [&](int64_t begin, int64_t end) {
    std::vector<double> sum(static_cast<size_t>(c)), squares(static_cast<size_t>(c));
    std::vector<float> scale(static_cast<size_t>(c)), shift(static_cast<size_t>(c));
    for (int64_t i = begin; i < end; ++i) {
      const float* xi = px + i * pixels * c;
      channelSums(xi, pixels, c, sum.data(), squares.data());
      const double count = double(pixels * per_group);
      for (int64_t g = 0; g < groups; ++g) {
        double s = 0, q = 0;
        for (int64_t ch = g * per_group; ch < (g + 1) * per_group; ++ch) {
          s += sum[size_t(ch)];
          q += squares[size_t(ch)];
        }
        const double mean = s / count;
        const double rstd = 1.0 / std::sqrt(std::max(q / count - mean * mean, 0.0) + eps);
        for (int64_t ch = g * per_group; ch < (g + 1) * per_group; ++ch) {
          const double a = rstd * (pg ? pg[ch] : 1.0f);
          scale[size_t(ch)] = float(a);
          shift[size_t(ch)] = float((pb ? pb[ch] : 0.0f) - mean * a);
        }
      }
      scaleShiftRelu(xi, pr ? pr + i * pixels * c : nullptr, po + i * pixels * c, pixels, c,
                     scale.data(), shift.data());
    }
  });
  return out;
}

torch::Tensor groupNormRelu(const torch::Tensor& x, const torch::nn::GroupNormImpl& norm,
                            const torch::Tensor& residual) {
  return groupNormRelu(x, norm.options.num_groups(), norm.weight, norm.bias, norm.options.eps(),
                       residual);
}

}  // namespace invd
