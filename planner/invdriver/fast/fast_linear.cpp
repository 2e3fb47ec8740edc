#include "planner/invdriver/fast/fast_linear.h"

#include <ATen/Parallel.h>
#include <ATen/record_function.h>

#include <algorithm>
#include <vector>

#include "planner/invdriver/fast/per_isa.h"

namespace invd {
namespace {

constexpr int64_t kMinRows = 64;
constexpr int64_t kMaxWidth = 512;   // K and N
constexpr int64_t kMinOutputs = 16;  // narrower outputs waste most of a panel: LibTorch's
constexpr int64_t kRows = 8;         // rows of x per register block
constexpr int64_t kCols = 32;        // output columns per register block (a panel of W^T)

// W (N, K) -> panels of kCols output columns, each K x kCols row-major (W^T's rows), the last
// panel zero-padded; the bias the same way (zeros when undefined).
void packPanels(const float* w, const float* bias, int64_t n, int64_t k, float* panels,
                float* padded_bias) {
  const int64_t count = (n + kCols - 1) / kCols;
  std::fill(panels, panels + count * k * kCols, 0.0f);
  std::fill(padded_bias, padded_bias + count * kCols, 0.0f);
  for (int64_t j = 0; j < n; ++j) {
    float* column = panels + (j / kCols) * k * kCols + j % kCols;
    for (int64_t p = 0; p < k; ++p) column[p * kCols] = w[j * k + p];
    if (bias) padded_bias[j] = bias[j];
  }
}

// Rows [i0, i0 + rows) of y (ld n) from x (row stride sx): per panel, kRows x kCols sums sit in
// registers while p runs over K, so each panel row loaded feeds kRows multiply-adds. Missing rows
// read a row of zeros and are not stored.
INVD_ISA_BODY void rowBlockBody(const float* __restrict x, int64_t sx,
                                const float* __restrict panels, const float* __restrict bias,
                                float* __restrict y, int64_t rows, int64_t k, int64_t n, bool relu,
                                const float* __restrict zeros) {
  const float* a[kRows];
  for (int64_t r = 0; r < kRows; ++r) a[r] = r < rows ? x + r * sx : zeros;
  for (int64_t j0 = 0; j0 < n; j0 += kCols) {
    const float* panel = panels + (j0 / kCols) * k * kCols;
    float acc[kRows][kCols];
    for (int64_t r = 0; r < kRows; ++r)
      for (int64_t j = 0; j < kCols; ++j) acc[r][j] = bias[j0 + j];
    for (int64_t p = 0; p < k; ++p) {
      const float* bp = panel + p * kCols;
      for (int64_t r = 0; r < kRows; ++r) {
        const float s = a[r][p];
        for (int64_t j = 0; j < kCols; ++j) acc[r][j] += s * bp[j];
      }
    }
    if (relu)
      for (int64_t r = 0; r < kRows; ++r)
        for (int64_t j = 0; j < kCols; ++j) acc[r][j] = std::max(acc[r][j], 0.0f);
    const int64_t cols = std::min(kCols, n - j0);
    for (int64_t r = 0; r < rows; ++r) std::copy(acc[r], acc[r] + cols, y + r * n + j0);
  }
}
INVD_PER_ISA_DISPATCH(rowBlock,
                      (const float* __restrict x, int64_t sx, const float* __restrict panels,
                       const float* __restrict bias, float* __restrict y, int64_t rows, int64_t k,
                       int64_t n, bool relu, const float* __restrict zeros),
                      (x, sx, panels, bias, y, rows, k, n, relu, zeros))

// The row stride of x viewed as (rows, K) without a copy, or 0 when it is not such a view.
int64_t rowStride(const torch::Tensor& x) {
  if (x.dim() < 1 || x.stride(-1) != 1) return 0;
  if (x.dim() == 1) return x.size(0);
  const int64_t sx = x.stride(-2);
  int64_t expected = sx * x.size(-2);
  for (int64_t d = x.dim() - 3; d >= 0; --d) {
    if (x.size(d) != 1 && x.stride(d) != expected) return 0;
    expected *= x.size(d);
  }
  return sx >= x.size(-1) || x.size(-2) == 1 ? sx : 0;
}

}  // namespace

bool usesFastLinear(const torch::Tensor& x, const torch::Tensor& weight) {
  if (torch::GradMode::is_enabled()) return false;  // training keeps LibTorch's exact kernels
  if (x.scalar_type() != torch::kFloat || weight.scalar_type() != torch::kFloat) return false;
  if (!x.device().is_cpu() || !weight.device().is_cpu() || weight.dim() != 2) return false;
  if (x.dim() < 2 || x.size(-1) != weight.size(1)) return false;
  const int64_t k = weight.size(1), n = weight.size(0), m = x.numel() / std::max<int64_t>(k, 1);
  return m >= kMinRows && k >= 1 && k <= kMaxWidth && n >= kMinOutputs && n <= kMaxWidth &&
         rowStride(x) > 0;
}

torch::Tensor linearRows(const torch::Tensor& x, const torch::Tensor& weight,
                         const torch::Tensor& bias, bool relu) {
  if (!usesFastLinear(x, weight) ||
      (bias.defined() && (bias.scalar_type() != torch::kFloat || bias.numel() != weight.size(0)))) {
    auto y = torch::linear(x, weight, bias);
    return relu ? torch::relu(y) : y;
  }
  RECORD_FUNCTION(kFastLinearProfileName, std::vector<c10::IValue>({x, weight}));
  const int64_t k = weight.size(1), n = weight.size(0), m = x.numel() / k;
  const int64_t sx = rowStride(x);
  const auto w = weight.contiguous();
  const auto b = bias.defined() ? bias.contiguous() : bias;
  const int64_t panel_count = (n + kCols - 1) / kCols;
  std::vector<float> panels(size_t(panel_count * k * kCols)),
      padded_bias(size_t(panel_count * kCols));
  packPanels(w.data_ptr<float>(), b.defined() ? b.data_ptr<float>() : nullptr, n, k, panels.data(),
             padded_bias.data());
  std::vector<int64_t> shape(x.sizes().begin(), x.sizes().end());
  shape.back() = n;
  auto y = torch::empty(shape, x.options());
  const float* px = x.data_ptr<float>();
  float* py = y.data_ptr<float>();
  static const float zeros[kMaxWidth] = {};
  const int64_t blocks = (m + kRows - 1) / kRows;
  // About 64k multiply-adds per task at least, so that small layers stay on one thread.
  const int64_t grain = std::max<int64_t>(1, 65536 / std::max<int64_t>(kRows * k * n, 1));
  at::parallel_for(0, blocks, grain, [&](int64_t begin, int64_t end) {
    for (int64_t blk = begin; blk < end; ++blk) {
      const int64_t i0 = blk * kRows, rows = std::min(kRows, m - i0);
      rowBlock(px + i0 * sx, sx, panels.data(), padded_bias.data(), py + i0 * n, rows, k, n, relu,
               zeros);
    }
  });
  return y;
}

torch::Tensor linearRows(const torch::Tensor& x, const torch::nn::LinearImpl& layer, bool relu) {
  return linearRows(x, layer.weight, layer.bias, relu);
}

}  // namespace invd
