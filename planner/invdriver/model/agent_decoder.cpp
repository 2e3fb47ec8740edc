#include "planner/invdriver/model/agent_decoder.h"

#include <cmath>

namespace invd {

AgentDecoderLayerImpl::AgentDecoderLayerImpl(const InvDriverConfig& c) {
  const int64_t d = c.embed_dim;
  self_attn = register_module("self_attn", AttentionBlock(d, c.num_heads, c.dropout));
  cross = register_module("cross", BevSamplingAttention(d, c.num_heads, c.sampling_points));
  ffn = register_module("ffn", Ffn(d, c.ffn_dim, c.dropout));
}

torch::Tensor AgentDecoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& pos,
                                             const torch::Tensor& reference,
                                             const torch::Tensor& bev) {
  auto y = self_attn(x, pos, x, pos);
  y = cross(y, pos, reference, bev);
  return ffn(y);
}

AgentDecoderImpl::AgentDecoderImpl(const InvDriverConfig& c) : config_(c) {
  const int64_t d = c.embed_dim;
  query_embed = register_parameter("query_embed", torch::randn({c.agent_queries, 2 * d}));
  reference = register_module("reference", torch::nn::Linear(d, 2));
  layers = register_module("layers", torch::nn::ModuleList());
  reg_heads = register_module("reg_heads", torch::nn::ModuleList());
  cls_heads = register_module("cls_heads", torch::nn::ModuleList());
  for (int i = 0; i < c.det_layers; ++i) {
    layers->push_back(AgentDecoderLayer(c));
    auto reg = Mlp(d, d, kBoxCode);
    auto cls = torch::nn::Linear(d, c.agent_classes);
    torch::NoGradGuard no_grad;
    // Start boxes as a 4.5 x 1.9 m car heading forward, at rest.
    reg->fc2->bias.zero_();
    reg->fc2->bias[2] = std::log(4.5);
    reg->fc2->bias[3] = std::log(1.9);
    reg->fc2->bias[5] = 1.0;
    cls->bias.fill_(-4.595);  // prior 0.01
    reg_heads->push_back(reg);
    cls_heads->push_back(cls);
  }
}

AgentDecoderOutput AgentDecoderImpl::forward(const torch::Tensor& bev) {
  const int64_t b = bev.size(0), d = config_.embed_dim;
  auto pos = query_embed.narrow(1, 0, d).unsqueeze(0).expand({b, -1, -1});
  auto x = query_embed.narrow(1, d, d).unsqueeze(0).expand({b, -1, -1});
  auto ref = torch::sigmoid(reference(pos));
  const BevRange range = BevRange::of(config_);
  AgentDecoderOutput out;
  for (size_t i = 0; i < layers->size(); ++i) {
    x = layers[i]->as<AgentDecoderLayer>()->forward(x, pos, ref, bev);
    auto raw = reg_heads[i]->as<Mlp>()->forward(x);  // (B, N, 8)
    auto centre01 = torch::sigmoid(inverseSigmoid(ref) + raw.narrow(2, 0, 2));
    auto boxes = torch::cat({range.denormalize(centre01), raw.narrow(2, 2, kBoxCode - 2)}, -1);
    out.layer_boxes.push_back(boxes);
    out.layer_logits.push_back(cls_heads[i]->as<torch::nn::Linear>()->forward(x));
    ref = centre01.detach();
  }
  out.logits = out.layer_logits.back();
  out.boxes = out.layer_boxes.back();
  out.centres01 = ref;
  out.features = x;
  out.pos = pos;
  return out;
}

}  // namespace invd
