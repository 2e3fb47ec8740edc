#include "planner/invdriver/model/depth_head.h"

#include "planner/invdriver/model/layers.h"

namespace invd {

DepthHeadImpl::DepthHeadImpl(const InvDriverConfig& c) {
  const int64_t in = c.backbone_channels.at(2);
  auto out = torch::nn::Conv2d(torch::nn::Conv2dOptions(in, c.depth_bins, 1));
  torch::nn::Sequential seq(conv3x3(in, in), groupNorm(in), torch::nn::Functional(torch::relu),
                            out);
  body = register_module("body", seq);
  torch::NoGradGuard no_grad;
  out->weight.zero_();
  out->bias.zero_();
}

torch::Tensor DepthHeadImpl::forward(const torch::Tensor& stride8) {
  return body->forward(stride8);
}

torch::Tensor depthBin(const torch::Tensor& metres, const InvDriverConfig& c) {
  const double width = (c.depth_max - c.depth_min) / c.depth_bins;
  auto bin = ((metres - c.depth_min) / width).floor().clamp(0, c.depth_bins - 1);
  return bin.masked_fill(metres <= 0, c.depth_bins - 1).to(torch::kLong);
}

torch::Tensor expectedDepth(const torch::Tensor& logits, const InvDriverConfig& c) {
  const double width = (c.depth_max - c.depth_min) / c.depth_bins;
  auto centres = torch::arange(c.depth_bins, logits.options()) * width + (c.depth_min + width / 2);
  const int64_t dim = logits.dim() - 3;
  std::vector<int64_t> shape(size_t(logits.dim()), 1);
  shape[size_t(dim)] = c.depth_bins;
  return (torch::softmax(logits, dim) * centres.view(shape)).sum(dim);
}

torch::Tensor featureCentreGrid(const torch::Tensor& u, const torch::Tensor& v, int64_t stride,
                                int64_t wf, int64_t hf) {
  // Feature k is centred on pixel stride * k, continuous coordinate stride * k + 0.5.
  const double offset = 0.5 * double(stride - 1);
  return torch::stack(
      {(u + offset) / double(stride * wf) * 2 - 1, (v + offset) / double(stride * hf) * 2 - 1}, -1);
}

torch::Tensor depthFactor(const torch::Tensor& probs, const torch::Tensor& grid8,
                          const torch::Tensor& depth, const InvDriverConfig& c) {
  const int64_t d = c.depth_bins;
  // (B*C, D, K, 1): every bin's probability at every point; a point between the outer cells'
  // centres and the image's edge takes the outer cell's (border padding), so that a uniform
  // distribution gives 1 up to the edge.
  auto sampled = torch::grid_sampler(probs, grid8.unsqueeze(2), 0, 1, false).squeeze(3);
  const auto inside = (grid8.select(-1, 0) > -1.5).to(probs.scalar_type());  // not the sentinel
  const double width = (c.depth_max - c.depth_min) / d;
  auto t = ((depth - c.depth_min) / width - 0.5).clamp(0, double(d - 1));
  auto lo = t.floor().to(torch::kLong);
  auto hi = (lo + 1).clamp_max(d - 1);
  auto frac = t - lo.to(t.scalar_type());
  auto p_lo = sampled.gather(1, lo.unsqueeze(1)).squeeze(1);
  auto p_hi = sampled.gather(1, hi.unsqueeze(1)).squeeze(1);
  return double(d) * (p_lo * (1 - frac) + p_hi * frac) * inside;
}

}  // namespace invd
