#include "planner/invdriver/fast/kernel_switch.h"

#include "planner/invdriver/fast/fast_linear.h"
#include "planner/invdriver/fast/fast_norm.h"

namespace invd {

bool FastKernelSwitch::fastInference(const torch::Tensor& x) const {
  return fast_kernels_ && !torch::GradMode::is_enabled() && x.scalar_type() == torch::kFloat &&
         x.device().is_cpu();
}

torch::Tensor FastKernelSwitch::linear(const torch::nn::Linear& layer, const torch::Tensor& x,
                                       bool relu) const {
  if (fast_kernels_) return linearRows(x, *layer, relu);
  auto y = torch::linear(x, layer->weight, layer->bias);  // LinearImpl::forward
  return relu ? torch::relu(y) : y;
}

torch::Tensor FastKernelSwitch::addNorm(const torch::nn::LayerNorm& norm, const torch::Tensor& x,
                                        const torch::Tensor& y) const {
  if (fast_kernels_) return residualLayerNorm(x, y, *norm);
  const auto& o = norm->options;  // LayerNormImpl::forward
  return torch::layer_norm(x + y, o.normalized_shape(), norm->weight, norm->bias, o.eps());
}

std::vector<int64_t> versionStamp(const std::vector<torch::Tensor>& tensors) {
  std::vector<int64_t> stamp;
  stamp.reserve(2 * tensors.size());
  for (const auto& t : tensors) {
    stamp.push_back(reinterpret_cast<int64_t>(t.data_ptr()));
    stamp.push_back(int64_t(t._version()));
  }
  return stamp;
}

}  // namespace invd
