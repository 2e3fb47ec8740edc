#include "planner/invdriver/kernel_switch.h"

#include "planner/invdriver/fast_linear.h"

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

}  // namespace invd
