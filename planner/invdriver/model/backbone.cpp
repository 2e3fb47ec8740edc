#include "planner/invdriver/model/backbone.h"

#include <iterator>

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
    if (stride_ == 8) stride8_end_ = seq->size();
  }
  body = register_module("body", seq);
  proj =
      register_module("proj", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, config.embed_dim, 1)));
}

torch::Tensor BackboneImpl::forwardLevels(const torch::Tensor& images, torch::Tensor* stride8) {
  TORCH_CHECK(images.dim() == 5, "Backbone: images must be (B, C, 3, H, W)");
  TORCH_CHECK(!stride8 || stride8_end_ > 0, "Backbone: no stride-8 stage");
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
    if (stride8 && size_t(std::distance(body->begin(), it)) + 1 == stride8_end_) *stride8 = x;
  }
  auto f = proj(x).contiguous();
  return f.view({b, c, f.size(1), f.size(2), f.size(3)});
}

}  // namespace invd
