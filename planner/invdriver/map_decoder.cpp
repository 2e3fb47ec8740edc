#include "planner/invdriver/map_decoder.h"

namespace invd {

MapDecoderLayerImpl::MapDecoderLayerImpl(const InvDriverConfig& c)
    : instances_(c.map_instances), points_(c.map_points) {
  const int64_t d = c.embed_dim;
  inter = register_module("inter", AttentionBlock(d, c.num_heads, c.dropout));
  cross = register_module("cross", BevSamplingAttention(d, c.num_heads, c.sampling_points));
  if (c.perception_intra) intra = register_module("intra", IntraAttention(intraOptions(c)));
  ffn = register_module("ffn", Ffn(d, c.ffn_dim, c.dropout));
}

torch::Tensor MapDecoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& pos,
                                           const torch::Tensor& reference,
                                           const torch::Tensor& bev) {
  const int64_t b = x.size(0), d = x.size(2), g = instances_, p = points_;
  // Decoupled inter-instance self-attention: for each point index, across instances.
  auto per_point = [&](const torch::Tensor& t) {
    return t.view({b, g, p, d}).transpose(1, 2).reshape({b * p, g, d});
  };
  auto y = inter(per_point(x), per_point(pos), per_point(x), per_point(pos));
  y = y.view({b, p, g, d}).transpose(1, 2).reshape({b, g * p, d});
  y = cross(y, pos, reference, bev);
  if (!intra.is_empty()) y = intra(y, p, pos);
  return ffn(y);
}

MapDecoderImpl::MapDecoderImpl(const InvDriverConfig& c) : config_(c) {
  const int64_t d = c.embed_dim, g = c.map_instances, p = c.map_points;
  instance_embed = register_parameter("instance_embed", torch::randn({g, 2 * d}));
  point_embed = register_parameter("point_embed", torch::randn({g * p, 2 * d}));
  reference = register_module("reference", torch::nn::Linear(d, 2));
  if (c.perception_intra)
    query_init = register_module("query_init", IntraAttention(intraOptions(c)));
  layers = register_module("layers", torch::nn::ModuleList());
  reg_heads = register_module("reg_heads", torch::nn::ModuleList());
  cls_heads = register_module("cls_heads", torch::nn::ModuleList());
  for (int i = 0; i < c.map_layers; ++i) {
    layers->push_back(MapDecoderLayer(c));
    reg_heads->push_back(Mlp(d, d, 2));
    auto cls = torch::nn::Linear(d, c.map_classes);
    torch::NoGradGuard no_grad;
    cls->bias.fill_(-4.595);  // prior 0.01 (focal loss convention)
    cls_heads->push_back(cls);
  }
}

MapDecoderOutput MapDecoderImpl::forward(const torch::Tensor& bev) {
  const int64_t b = bev.size(0), d = config_.embed_dim;
  const int64_t g = config_.map_instances, p = config_.map_points;
  // Hybrid queries: instance embedding + its own (not shared) point embeddings.
  auto q = (instance_embed.unsqueeze(1) + point_embed.view({g, p, 2 * d})).view({g * p, 2 * d});
  auto pos = q.narrow(1, 0, d).unsqueeze(0).expand({b, -1, -1});
  auto x = q.narrow(1, d, d).unsqueeze(0).expand({b, -1, -1});
  auto ref = torch::sigmoid(reference(pos));  // (B, G*P, 2)
  if (!query_init.is_empty()) x = query_init(x, p, pos);

  MapDecoderOutput out;
  for (size_t i = 0; i < layers->size(); ++i) {
    x = layers[i]->as<MapDecoderLayer>()->forward(x, pos, ref, bev);
    auto delta = reg_heads[i]->as<Mlp>()->forward(x);
    auto pts = torch::sigmoid(inverseSigmoid(ref) + delta);  // (B, G*P, 2)
    auto inst = x.view({b, g, p, d}).mean(2);
    out.layer_points.push_back(pts.view({b, g, p, 2}));
    out.layer_logits.push_back(cls_heads[i]->as<torch::nn::Linear>()->forward(inst));
    ref = pts.detach();
    out.instance_features = inst;
  }
  out.points = out.layer_points.back();
  out.logits = out.layer_logits.back();
  out.features = x;
  return out;
}

}  // namespace invd
