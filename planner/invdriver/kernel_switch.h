// The switch a module carries between the planner's own inference kernels (fast_*.h) and
// LibTorch's: InvDriverModelImpl::setReferenceKernels turns it off in every module that has one,
// for the A/B baseline of `invdrive bench planner` and the FastInference tests.
#pragma once

#include <torch/torch.h>

namespace invd {

class FastKernelSwitch {
 public:
  virtual ~FastKernelSwitch() = default;
  void setFastKernels(bool on) { fast_kernels_ = on; }
  bool fastKernels() const { return fast_kernels_; }

 protected:
  // The fast inference path: the switch on, autograd off, and x float32 on the CPU.
  bool fastInference(const torch::Tensor& x) const;
  // layer(x), then ReLU when `relu`: through linearRows (fast_linear.h) when the switch is on,
  // which itself keeps LibTorch's linear with autograd on; otherwise what the module computes.
  torch::Tensor linear(const torch::nn::Linear& layer, const torch::Tensor& x,
                       bool relu = false) const;

 private:
  bool fast_kernels_ = true;
};

}  // namespace invd
