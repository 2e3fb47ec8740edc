#include "planner/invdriver/model/gt_perception.h"

namespace invd {

torch::Tensor keyMaskFromLabels(const torch::Tensor& labels) {
  auto present = (labels >= 0).to(torch::kFloat);
  return ((1.0 - present) * -1e9).view({labels.size(0), 1, 1, labels.size(1)});
}

torch::Tensor logitsFromLabels(const torch::Tensor& labels, int64_t classes) {
  auto onehot = torch::one_hot(labels.clamp_min(0), classes).to(torch::kFloat);
  onehot = onehot * (labels >= 0).unsqueeze(-1).to(torch::kFloat);
  return onehot * 20.0 - 10.0;
}

GtPerceptionImpl::GtPerceptionImpl(const InvDriverConfig& c) : config_(c) {
  const int64_t d = c.embed_dim;
  point_encoder = register_module("point_encoder", PositionEncoder(d));
  instance_mlp = register_module("instance_mlp", Mlp(d, d, d));
  map_class_embed = register_parameter("map_class_embed", torch::randn({c.map_classes, d}));
  intra_layers = register_module("intra_layers", torch::nn::ModuleList());
  ffns = register_module("ffns", torch::nn::ModuleList());
  if (c.perception_intra)
    for (int i = 0; i < c.map_layers; ++i) {
      intra_layers->push_back(IntraAttention(intraOptions(c)));
      ffns->push_back(Ffn(d, c.ffn_dim, c.dropout));
    }
  // Box code (scaled to order one) and the class one-hot.
  agent_mlp = register_module("agent_mlp", Mlp(kBoxCode + c.agent_classes, d, d));
}

GtPerceptionOutput GtPerceptionImpl::forward(const GroundTruthScene& s) {
  const auto& c = config_;
  const int64_t b = s.map_points.size(0), mi = s.map_points.size(1), mp = c.map_points;
  const int64_t d = c.embed_dim, na = s.agent_boxes.size(1);
  TORCH_CHECK(s.map_points.dim() == 4 && mi <= c.map_instances && s.map_points.size(2) == mp &&
                  s.map_points.size(3) == 2,
              "GtPerception: map_points must be (B, M <= ", c.map_instances, ", ", mp, ", 2)");
  TORCH_CHECK(s.map_labels.sizes() == torch::IntArrayRef({b, mi}),
              "GtPerception: map_labels must be (B, M)");
  TORCH_CHECK(
      s.agent_boxes.dim() == 3 && na <= c.agent_queries && s.agent_boxes.size(2) == kBoxCode,
      "GtPerception: agent_boxes must be (B, A <= ", c.agent_queries, ", 8)");
  TORCH_CHECK(s.agent_labels.sizes() == torch::IntArrayRef({b, na}),
              "GtPerception: agent_labels must be (B, A)");
  const BevRange range = BevRange::of(c);
  GtPerceptionOutput out;

  // Map: point queries from the positions, plus the pooled instance query and the class.
  const auto map_present = (s.map_labels >= 0).to(s.map_points.scalar_type());
  out.map_points01 = range.normalize(s.map_points);
  auto points = point_encoder(out.map_points01);  // (B, M_I, M_P, d)
  auto instance =
      instance_mlp(std::get<0>(points.max(2))) +
      map_class_embed.index_select(0, s.map_labels.clamp_min(0).flatten()).view({b, mi, d});
  auto x = (points + instance.unsqueeze(2)) * map_present.view({b, mi, 1, 1});
  x = x.reshape({b, mi * mp, d});
  for (size_t i = 0; i < intra_layers->size(); ++i) {
    x = intra_layers[i]->as<IntraAttention>()->forward(x, mp);
    x = ffns[i]->as<Ffn>()->forward(x);
  }
  out.map_features = x.view({b, mi, mp, d}).mean(2);
  out.map_centres01 = out.map_points01.mean(2);
  out.map_mask = keyMaskFromLabels(s.map_labels);
  out.map_logits = logitsFromLabels(s.map_labels, c.map_classes);

  // Agents: the box code scaled to order one (x / 30, y / 15, log sizes, sin, cos, v / 10).
  const auto agent_present = (s.agent_labels >= 0).to(s.agent_boxes.scalar_type()).unsqueeze(-1);
  auto scale =
      torch::tensor({1.0 / 30, 1.0 / 15, 1.0, 1.0, 1.0, 1.0, 0.1, 0.1}, s.agent_boxes.options());
  auto cls =
      torch::one_hot(s.agent_labels.clamp_min(0), c.agent_classes).to(s.agent_boxes.scalar_type());
  auto feats = torch::cat({s.agent_boxes * scale, cls}, -1) * agent_present;
  out.agent_features = agent_mlp(feats);
  out.agent_centres01 = range.normalize(s.agent_boxes.narrow(2, 0, 2));
  out.agent_mask = keyMaskFromLabels(s.agent_labels);
  out.agent_logits = logitsFromLabels(s.agent_labels, c.agent_classes);
  return out;
}

}  // namespace invd
