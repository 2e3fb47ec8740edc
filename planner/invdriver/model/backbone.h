// InVDriver's image backbone: a small CNN (stride-2 stages to stride 16, GroupNorm, residual
// blocks) shared over the six cameras, projected to the embedding width d.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/fast/kernel_switch.h"
#include "planner/invdriver/model/config.h"

namespace invd {

class BackboneImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  explicit BackboneImpl(const InvDriverConfig& config);
  // images (B, C, 3, H, W) normalised -> features (B, C, d, H/16, W/16) (rounded up).
  torch::Tensor forward(const torch::Tensor& images) { return forwardLevels(images, nullptr); }
  // The same, and with stride8 the third stage's output (B*C, channels[2], H/8, W/8), the level
  // the depth head reads.
  torch::Tensor forwardLevels(const torch::Tensor& images, torch::Tensor* stride8);
  int64_t stride() const { return stride_; }
  // With the switch on (the default; FastKernelSwitch), inference with autograd off runs the
  // convolutions channels last, which oneDNN takes without reordering every activation to its
  // blocked layout and back; off keeps LibTorch's default layout (the `bench` reference).

  torch::nn::Sequential body{nullptr};
  torch::nn::Conv2d proj{nullptr};

 private:
  int64_t stride_ = 1;
  size_t stride8_end_ = 0;  // modules of body up to the end of the stride-8 stage
};
TORCH_MODULE(Backbone);

}  // namespace invd
