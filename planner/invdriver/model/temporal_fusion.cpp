#include "planner/invdriver/model/temporal_fusion.h"

namespace invd {

torch::Tensor warpPreviousBev(const torch::Tensor& prev, const torch::Tensor& motion,
                              const InvDriverConfig& c) {
  TORCH_CHECK(
      prev.dim() == 4 && motion.dim() == 2 && motion.size(0) == prev.size(0) && motion.size(1) == 3,
      "warpPreviousBev: prev (B, d, Hb, Wb) and motion (B, 3)");
  const auto opts = prev.options();
  const double cx = (c.range_x_max - c.range_x_min) / c.bev_size_x;
  const double cy = (c.range_y_max - c.range_y_min) / c.bev_size_y;
  auto xs = torch::arange(c.bev_size_x, opts) * cx + (c.range_x_min + 0.5 * cx);
  auto ys = torch::arange(c.bev_size_y, opts) * cy + (c.range_y_min + 0.5 * cy);
  auto mesh = torch::meshgrid({ys, xs}, "ij");              // (Hb, Wb) each
  auto x = mesh[1].unsqueeze(0), y = mesh[0].unsqueeze(0);  // (1, Hb, Wb)
  auto m = motion.to(prev.scalar_type());
  auto dx = m.select(1, 0).view({-1, 1, 1}), dy = m.select(1, 1).view({-1, 1, 1});
  auto cos = torch::cos(m.select(1, 2)).view({-1, 1, 1});
  auto sin = torch::sin(m.select(1, 2)).view({-1, 1, 1});
  auto px = cos * x - sin * y + dx;  // the cell centre in the previous ego frame
  auto py = sin * x + cos * y + dy;
  // grid_sample's [-1, 1] spans the grid's outer edges (align_corners false): the range's.
  auto u = (px - c.range_x_min) / (c.range_x_max - c.range_x_min) * 2 - 1;
  auto v = (py - c.range_y_min) / (c.range_y_max - c.range_y_min) * 2 - 1;
  return torch::grid_sampler(prev, torch::stack({u, v}, -1), /*bilinear*/ 0, /*zeros*/ 0,
                             /*align_corners=*/false);
}

TemporalFusionImpl::TemporalFusionImpl(const InvDriverConfig& config) : config_(config) {
  const int d = config.embed_dim;
  // 5x5 then 3x3 dilated by 2: a receptive field of 9 cells (about 11 m), more than a car at
  // 10 m/s moves between ticks 0.5 s apart.
  mix = register_module("mix", torch::nn::Conv2d(torch::nn::Conv2dOptions(2 * d, d, 5).padding(2)));
  out = register_module(
      "out", torch::nn::Conv2d(torch::nn::Conv2dOptions(d, d, 3).padding(2).dilation(2)));
  torch::NoGradGuard no_grad;
  out->weight.zero_();
  out->bias.zero_();
}

torch::Tensor TemporalFusionImpl::forward(const torch::Tensor& current, const torch::Tensor& prev,
                                          const torch::Tensor& motion, const torch::Tensor& valid) {
  torch::Tensor warped;
  if (prev.defined()) {
    TORCH_CHECK(prev.sizes() == current.sizes(),
                "TemporalFusion: the previous BEV must have the current one's shape");
    warped = warpPreviousBev(prev.to(current.scalar_type()), motion, config_);
    if (valid.defined()) warped = warped * valid.to(current.scalar_type()).view({-1, 1, 1, 1});
  } else {
    warped = torch::zeros_like(current);
  }
  return current + out(torch::relu(mix(torch::cat({current, warped}, 1))));
}

}  // namespace invd
