// The switch a module carries between the planner's own inference kernels (fast_*.h) and
// LibTorch's: InvDriverModelImpl::setReferenceKernels turns it off in every module that has one,
// for the A/B baseline of `invdrive bench planner` and the FastInference tests.
#pragma once

#include <torch/torch.h>

#include <vector>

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
  // norm(x + y): through residualLayerNorm (fast_norm.h) when the switch is on, which itself
  // keeps LibTorch's add and layer_norm with autograd on; otherwise what the modules compute.
  torch::Tensor addNorm(const torch::nn::LayerNorm& norm, const torch::Tensor& x,
                        const torch::Tensor& y) const;

 private:
  bool fast_kernels_ = true;
};

// The identity (data pointer) and version counter of each tensor: an equal stamp means that none
// was replaced or changed in place since, so that a result computed from them can be reused (the
// fast path's caches of constant results).
std::vector<int64_t> versionStamp(const std::vector<torch::Tensor>& tensors);

}  // namespace invd
