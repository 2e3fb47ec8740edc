// Camera depth for the lift (BEVDepth's bins): a head on the backbone's stride-8 level that gives
// each feature cell a distribution over depth bins, the bins' arithmetic, and the probability a
// depth distribution gives a pillar point's own depth along its camera ray.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/model/config.h"

namespace invd {

class DepthHeadImpl : public torch::nn::Module {
 public:
  explicit DepthHeadImpl(const InvDriverConfig& config);
  // stride-8 features (B*C, channels, H8, W8) -> logits (B*C, depth_bins, H8, W8). The output
  // layer starts at zero: a uniform distribution, under which depth_lift lifts as without it.
  torch::Tensor forward(const torch::Tensor& stride8);
  torch::nn::Sequential body{nullptr};
};
TORCH_MODULE(DepthHead);

// The bin of each depth in metres (any shape) as int64: bins of equal width over [depth_min,
// depth_max], nearer depths in bin 0, farther ones and the sky (0) in the last bin.
torch::Tensor depthBin(const torch::Tensor& metres, const InvDriverConfig& config);
// The expected depth of logits (..., depth_bins, H, W) over the bins' centres, (..., H, W).
torch::Tensor expectedDepth(const torch::Tensor& logits, const InvDriverConfig& config);

// grid_sample coordinates on a feature map of stride `stride` and size wf x hf whose cell k is
// centred on image pixel stride * k (3x3 stride-2 convolutions with padding 1), for continuous
// pixel coordinates u, v.
torch::Tensor featureCentreGrid(const torch::Tensor& u, const torch::Tensor& v, int64_t stride,
                                int64_t wf, int64_t hf);

// depth_bins times the probability that `probs` (B*C, D, H8, W8) gives each point's depth
// (B*C, K) metres at its stride-8 grid coordinates grid8 (B*C, K, 2), interpolated linearly
// between the two nearest bin centres: (B*C, K); 1 everywhere in the image for a uniform
// distribution, 0 for points whose grid coordinates are the outside sentinel (-2).
torch::Tensor depthFactor(const torch::Tensor& probs, const torch::Tensor& grid8,
                          const torch::Tensor& depth, const InvDriverConfig& config);

}  // namespace invd
