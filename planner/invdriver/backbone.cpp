#include "planner/invdriver/backbone.h"

#include <algorithm>

namespace invd {
namespace {

torch::nn::GroupNorm groupNorm(int64_t channels) {
  int64_t groups = std::min<int64_t>(8, channels);
  while (channels % groups != 0) --groups;
  return torch::nn::GroupNorm(torch::nn::GroupNormOptions(groups, channels));
}

torch::nn::Conv2d conv3x3(int64_t in, int64_t out, int64_t stride) {
  return torch::nn::Conv2d(
      torch::nn::Conv2dOptions(in, out, 3).stride(stride).padding(1).bias(false));
}

// conv-GN-ReLU-conv-GN + identity, ReLU.
class ResBlockImpl : public torch::nn::Module {
 public:
  explicit ResBlockImpl(int64_t c) {
    conv1 = register_module("conv1", conv3x3(c, c, 1));
    gn1 = register_module("gn1", groupNorm(c));
    conv2 = register_module("conv2", conv3x3(c, c, 1));
    gn2 = register_module("gn2", groupNorm(c));
  }
  torch::Tensor forward(const torch::Tensor& x) {
    auto h = torch::relu(gn1(conv1(x)));
    return torch::relu(x + gn2(conv2(h)));
  }
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
  torch::nn::GroupNorm gn1{nullptr}, gn2{nullptr};
};
TORCH_MODULE(ResBlock);

}  // namespace

BackboneImpl::BackboneImpl(const InvDriverConfig& config) {
  torch::nn::Sequential seq;
  int64_t in = 3;
  for (int c : config.backbone_channels) {
    seq->push_back(conv3x3(in, c, 2));
    seq->push_back(groupNorm(c));
    seq->push_back(torch::nn::Functional(torch::relu));
    for (int i = 0; i < config.backbone_blocks; ++i) seq->push_back(ResBlock(c));
    in = c;
    stride_ *= 2;
  }
  body = register_module("body", seq);
  proj =
      register_module("proj", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, config.embed_dim, 1)));
}

torch::Tensor BackboneImpl::forward(const torch::Tensor& images) {
  TORCH_CHECK(images.dim() == 5, "Backbone: images must be (B, C, 3, H, W)");
  const int64_t b = images.size(0), c = images.size(1);
  auto x = images.flatten(0, 1);
  if (fast_kernels_ && !torch::GradMode::is_enabled() && x.device().is_cpu())
    x = x.contiguous(torch::MemoryFormat::ChannelsLast);
  auto f = proj(body->forward(x)).contiguous();
  return f.view({b, c, f.size(1), f.size(2), f.size(3)});
}

}  // namespace invd
