#include "planner/invdriver/model/map_decoder.h"

#include "planner/invdriver/profiled_stage.h"

namespace invd {

MapDecoderLayerImpl::MapDecoderLayerImpl(const InvDriverConfig& c) : points_(c.map_points) {
  const int64_t d = c.embed_dim;
  inter = register_module("inter", AttentionBlock(d, c.num_heads, c.dropout));
  cross = register_module("cross", BevSamplingAttention(d, c.num_heads, c.sampling_points));
  if (c.perception_intra) intra = register_module("intra", IntraAttention(intraOptions(c)));
  ffn = register_module("ffn", Ffn(d, c.ffn_dim, c.dropout));
}

torch::Tensor MapDecoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& pos,
                                           const torch::Tensor& reference,
                                           const torch::Tensor& bev) {
  const int64_t p = points_;
  // Decoupled inter-instance self-attention: for each point index, across instances (query
  // i * P + j is point j of instance i).
  auto y =
      profiledStage("invd::map_decoder/inter", [&] { return inter->forwardPerResidue(x, pos, p); });
  y = profiledStage("invd::map_decoder/cross", [&] { return cross(y, pos, reference, bev); });
  if (!intra.is_empty())
    y = profiledStage("invd::map_decoder/intra", [&] { return intra(y, p, pos); });
  return profiledStage("invd::map_decoder/ffn", [&] { return ffn(y); });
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

std::vector<int64_t> MapDecoderImpl::parameterStamp() {
  std::vector<torch::Tensor> inputs = reference->parameters();
  inputs.push_back(instance_embed);
  inputs.push_back(point_embed);
  if (!query_init.is_empty())
    for (const auto& t : query_init->parameters()) inputs.push_back(t);
  return versionStamp(inputs);
}

std::pair<torch::Tensor, torch::Tensor> MapDecoderImpl::initialQueries(const torch::Tensor& x,
                                                                       const torch::Tensor& pos) {
  auto ref = torch::sigmoid(reference(pos));  // (B, G*P, 2)
  if (query_init.is_empty()) return {x, ref};
  return {profiledStage("invd::map_decoder/query_init",
                        [&] { return query_init(x, config_.map_points, pos); }),
          ref};
}

MapDecoderOutput MapDecoderImpl::forward(const torch::Tensor& bev) {
  const int64_t b = bev.size(0), d = config_.embed_dim;
  const int64_t g = config_.map_instances, p = config_.map_points;
  // Hybrid queries: instance embedding + its own (not shared) point embeddings.
  auto q = (instance_embed.unsqueeze(1) + point_embed.view({g, p, 2 * d})).view({g * p, 2 * d});
  auto pos = q.narrow(1, 0, d).unsqueeze(0);
  auto x = q.narrow(1, d, d).unsqueeze(0);
  torch::Tensor ref;
  if (fastKernels() && !is_training() && !torch::GradMode::is_enabled()) {
    auto stamp = parameterStamp();
    if (stamp != cache_stamp_ || !cached_x_.defined()) {
      std::tie(cached_x_, cached_ref_) = initialQueries(x, pos);
      cache_stamp_ = std::move(stamp);
    }
    x = cached_x_;
    ref = cached_ref_;
  } else {
    std::tie(x, ref) = initialQueries(x.expand({b, -1, -1}), pos.expand({b, -1, -1}));
  }
  pos = pos.expand({b, -1, -1});
  x = x.expand({b, -1, -1});
  ref = ref.expand({b, -1, -1});

  MapDecoderOutput out;
  for (size_t i = 0; i < layers->size(); ++i) {
    x = layers[i]->as<MapDecoderLayer>()->forward(x, pos, ref, bev);
    RECORD_USER_SCOPE("invd::map_decoder/heads");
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
