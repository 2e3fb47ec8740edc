#include "planner/invdriver/model/bev_heads.h"

#include <cmath>

#include "planner/bev_raster.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

BevHeadsImpl::BevHeadsImpl(const InvDriverConfig& c) {
  const int64_t d = c.embed_dim;
  auto conv1x1 = [d](int64_t out) {
    return torch::nn::Conv2d(torch::nn::Conv2dOptions(d, out, 1));
  };
  trunk = register_module("trunk", torch::nn::Sequential(conv3x3(d, d), groupNorm(d),
                                                         torch::nn::Functional(torch::relu)));
  rasters = register_module("rasters", conv1x1(kBevRasterChannels));
  heatmap = register_module("heatmap", conv1x1(1));
  boxes = register_module("boxes", conv1x1(kBevBoxCode));
  torch::NoGradGuard no_grad;
  // Rare positives at the start (CenterPoint's prior of 0.1 for the heatmap).
  rasters->bias.fill_(-std::log(9.0));
  heatmap->bias.fill_(-std::log(9.0));
}

BevHeadsOutput BevHeadsImpl::forward(const torch::Tensor& bev) {
  auto x = trunk->forward(bev);
  return {rasters(x), heatmap(x), boxes(x)};
}

}  // namespace invd
