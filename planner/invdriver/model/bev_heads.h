// Dense heads on the BEV features (TransFuser's BEV decoder and CenterPoint's centre head, small):
// per-cell logits of the rasters of planner/bev_raster.h, a centre heatmap and box regression.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/model/config.h"

namespace invd {

struct BevHeadsOutput {
  torch::Tensor rasters;  // (B, kBevRasterChannels, Hb, Wb) logits
  torch::Tensor heatmap;  // (B, 1, Hb, Wb) logits of an agent centre in the cell
  torch::Tensor boxes;    // (B, kBevBoxCode, Hb, Wb): BevRaster::boxes' code
};

class BevHeadsImpl : public torch::nn::Module {
 public:
  explicit BevHeadsImpl(const InvDriverConfig& config);
  // bev (B, d, Hb, Wb).
  BevHeadsOutput forward(const torch::Tensor& bev);
  torch::nn::Sequential trunk{nullptr};
  torch::nn::Conv2d rasters{nullptr}, heatmap{nullptr}, boxes{nullptr};
};
TORCH_MODULE(BevHeads);

}  // namespace invd
