#include "planner/invdriver/model/motion_decoder.h"

namespace invd {

MotionDecoderLayerImpl::MotionDecoderLayerImpl(const InvDriverConfig& c)
    : points_(c.motion_points) {
  const int64_t d = c.embed_dim;
  map_cross = register_module("map_cross", AttentionBlock(d, c.num_heads, c.dropout));
  if (c.prediction_intra) intra = register_module("intra", IntraAttention(intraOptions(c)));
  ffn = register_module("ffn", Ffn(d, c.ffn_dim, c.dropout));
}

torch::Tensor MotionDecoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& pos,
                                              const torch::Tensor& map_features,
                                              const torch::Tensor& map_pos,
                                              const torch::Tensor& map_mask) {
  auto y = map_cross(x, pos, map_features, map_pos, map_mask);
  if (!intra.is_empty()) y = intra(y, points_, pos);
  return ffn(y);
}

MotionDecoderImpl::MotionDecoderImpl(const InvDriverConfig& c) : config_(c) {
  const int64_t d = c.embed_dim;
  mode_embed = register_parameter("mode_embed", torch::randn({c.motion_modes, d}));
  point_embed = register_parameter("point_embed", torch::randn({c.motion_points, d}));
  agent_pos = register_module("agent_pos", PositionEncoder(d));
  map_pos = register_module("map_pos", PositionEncoder(d));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.motion_layers; ++i) layers->push_back(MotionDecoderLayer(c));
  reg_head = register_module("reg_head", Mlp(d, d, 2));
  cls_head = register_module("cls_head", Mlp(d, d, 1));
}

MotionDecoderOutput MotionDecoderImpl::forward(const torch::Tensor& agent_features,
                                               const torch::Tensor& agent_centres01,
                                               const torch::Tensor& map_features,
                                               const torch::Tensor& map_centres01,
                                               const torch::Tensor& map_mask) {
  const int64_t b = agent_features.size(0), a = agent_features.size(1), d = config_.embed_dim;
  const int64_t m = config_.motion_modes, p = config_.motion_points;
  // Point queries: agent feature + mode embedding + point embedding -> (B, A*M*P, d).
  auto x = agent_features.view({b, a, 1, 1, d}) + mode_embed.view({1, 1, m, 1, d}) +
           point_embed.view({1, 1, 1, p, d});
  x = x.reshape({b, a * m * p, d});
  auto pos = agent_pos(agent_centres01)
                 .view({b, a, 1, d})
                 .expand({b, a, m * p, d})
                 .reshape({b, a * m * p, d});
  auto mpos = map_pos(map_centres01);
  for (const auto& layer : *layers)
    x = layer->as<MotionDecoderLayer>()->forward(x, pos, map_features, mpos, map_mask);
  auto steps = reg_head(x).view({b, a, m, p, 2});
  MotionDecoderOutput out;
  out.trajectories = steps.cumsum(3);
  out.mode_features = x.view({b, a, m, p, d}).mean(3);
  out.logits = cls_head(out.mode_features).squeeze(-1);
  return out;
}

}  // namespace invd
