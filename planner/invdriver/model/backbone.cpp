#include "planner/invdriver/model/backbone.h"

#include "planner/invdriver/fast/fast_norm.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

BackboneImpl::BackboneImpl(const InvDriverConfig& config) {
  torch::nn::Sequential seq;
  int64_t in = 3;
  for (int c : config.backbone_channels) {
    seq->push_back(conv3x3(in, c, 2));
    seq->push_back(groupNorm(c));
    seq->push_back(torch::nn::Functional(torch::relu));
    for (int i = 0; i < config.backbone_blocks; ++i) seq->push_back(ConvResBlock(c));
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
  if (fastInference(x)) x = x.contiguous(torch::MemoryFormat::ChannelsLast);
  // body->forward(x), with each stage's GroupNorm and ReLU as one step (fast_norm.h).
  for (auto it = body->begin(); it != body->end(); ++it) {
    const auto* norm = it->ptr()->as<torch::nn::GroupNormImpl>();
    const auto next = std::next(it);
    if (norm && next != body->end() && next->ptr()->as<torch::nn::FunctionalImpl>()) {
      x = groupNormRelu(x, *norm);  // the stage's Functional is torch::relu
      it = next;
    } else {
      x = it->forward(x);
    }
  }
  auto f = proj(x).contiguous();
  return f.view({b, c, f.size(1), f.size(2), f.size(3)});
}

}  // namespace invd
