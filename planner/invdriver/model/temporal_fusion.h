// The temporal BEV input (temporal_bev, BEVDet4D's idea, small): the previous tick's BEV features,
// moved into the current ego frame by the ego's motion, are stacked with the current ones and
// fused by two convolutions, so that the decoders can tell a stopped car from one moving with
// the ego, which one frame cannot show.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/model/config.h"

namespace invd {

// prev (B, d, Hb, Wb) resampled at the current cells' positions: motion (B, 3) is the current
// ego pose in the previous ego frame (EgoMotion's dx, dy, dyaw); cells that fall outside the
// previous grid read zero.
torch::Tensor warpPreviousBev(const torch::Tensor& prev, const torch::Tensor& motion,
                              const InvDriverConfig& config);

class TemporalFusionImpl : public torch::nn::Module {
 public:
  explicit TemporalFusionImpl(const InvDriverConfig& config);
  // current + conv(relu(conv([current, warped previous]))). The last convolution starts at zero,
  // so a model fine-tuned from a single-frame checkpoint starts as that checkpoint. prev
  // undefined, or valid (B) 0 for a sample: that sample's previous features read as zero.
  torch::Tensor forward(const torch::Tensor& current, const torch::Tensor& prev,
                        const torch::Tensor& motion, const torch::Tensor& valid);
  torch::nn::Conv2d mix{nullptr}, out{nullptr};

 private:
  InvDriverConfig config_;
};
TORCH_MODULE(TemporalFusion);

}  // namespace invd
