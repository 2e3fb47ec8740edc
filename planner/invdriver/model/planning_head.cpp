#include "planner/invdriver/model/planning_head.h"

#include "planner/invdriver/model/route_frame.h"
#include "sim/world/route_ahead.h"

namespace invd {

PlanningLayerImpl::PlanningLayerImpl(const InvDriverConfig& c) : points_(c.plan_points) {
  const int64_t d = c.embed_dim;
  agent_cross = register_module("agent_cross", AttentionBlock(d, c.num_heads, c.dropout));
  map_cross = register_module("map_cross", AttentionBlock(d, c.num_heads, c.dropout));
  if (c.planning_intra) intra = register_module("intra", IntraAttention(intraOptions(c)));
  ffn = register_module("ffn", Ffn(d, c.ffn_dim, c.dropout));
}

torch::Tensor PlanningLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& pos,
                                         const torch::Tensor& agents,
                                         const torch::Tensor& agent_pos, const torch::Tensor& map,
                                         const torch::Tensor& map_pos,
                                         const torch::Tensor& agent_mask,
                                         const torch::Tensor& map_mask) {
  auto y = agent_cross(x, pos, agents, agent_pos, agent_mask);
  y = map_cross(y, pos, map, map_pos, map_mask);
  if (!intra.is_empty()) y = intra(y, points_, pos);
  return ffn(y);
}

PlanningHeadImpl::PlanningHeadImpl(const InvDriverConfig& c) : config_(c) {
  const int64_t d = c.embed_dim;
  ego_query = register_parameter("ego_query", torch::randn({1, d}));
  mode_embed = register_parameter("mode_embed", torch::randn({c.plan_modes, d}));
  point_embed = register_parameter("point_embed", torch::randn({c.plan_points, d}));
  if (c.ego_status) status_mlp = register_module("status_mlp", Mlp(3, d, d));
  if (usesTarget(c)) {
    target_mlp = register_module("target_mlp", Mlp(2, d, d));
    // Zero output at first: a model fine-tuned from one without the target starts as that model.
    torch::NoGradGuard no_grad;
    for (auto& p : target_mlp->fc2->parameters()) p.zero_();
  }
  if (c.route_points) {  // zero output at first, as the target's
    route_mlp = register_module("route_mlp", Mlp(2 * kRouteAheadPoints, d, d));
    torch::NoGradGuard no_grad;
    for (auto& p : route_mlp->fc2->parameters()) p.zero_();
  }
  query_norm =
      register_module("query_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  ego_pos = register_module("ego_pos", PositionEncoder(d));
  agent_pos = register_module("agent_pos", PositionEncoder(d));
  map_pos = register_module("map_pos", PositionEncoder(d));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.plan_layers; ++i) layers->push_back(PlanningLayer(c));
  head = register_module("head", Mlp(d, d, 2));
  if (c.plan_prior) prior = register_module("prior", EgoMlp(planPriorConfig(c)));
}

EgoMlpConfig planPriorConfig(const InvDriverConfig& c) {
  EgoMlpConfig p;
  p.future_steps = c.plan_points;
  p.target = usesTarget(c);
  p.ego_status = c.ego_status;
  return p;
}

torch::Tensor PlanningHeadImpl::priorPlan(const torch::Tensor& ego_status,
                                          const torch::Tensor& target) {
  const int64_t b = ego_status.size(0), k = config_.plan_modes;
  // Mode m is the command m's trajectory; under navigation "target" every mode is "straight".
  auto command = usesCommand(config_) ? torch::arange(k, torch::kLong).repeat({b})
                                      : torch::full({b * k}, int64_t(2), torch::kLong);
  auto rep = [&](const torch::Tensor& t) { return t.repeat_interleave(k, 0); };
  auto out = prior(rep(ego_status), command.to(ego_status.device()),
                   target.defined() ? rep(target) : target);
  return out.view({b, k, config_.plan_points, 2});
}

torch::Tensor PlanningHeadImpl::queries(const torch::Tensor& ego_status,
                                        const torch::Tensor& target, const torch::Tensor& route) {
  const int64_t b = ego_status.size(0), d = config_.embed_dim;
  const int64_t k = config_.plan_modes, p = config_.plan_points;
  auto ego = ego_query.expand({b, d});
  if (!status_mlp.is_empty()) {
    // Scale the status to order one: speed / 10 m/s, accel / 3 m/s^2, yaw rate / 0.5 rad/s.
    auto scale = torch::tensor({0.1, 1.0 / 3.0, 2.0}, ego_status.options());
    ego = ego + status_mlp(ego_status * scale);
  }
  if (!target_mlp.is_empty()) {
    TORCH_CHECK(target.defined() && target.sizes() == torch::IntArrayRef({b, 2}),
                "PlanningHead: target must be (B, 2)");
    ego = ego + target_mlp(target / 30.0);  // metres / the target distance: order one
  }
  if (!route_mlp.is_empty()) {
    TORCH_CHECK(route.defined() && route.sizes() == torch::IntArrayRef({b, kRouteAheadPoints, 2}),
                "PlanningHead: route must be (B, ", kRouteAheadPoints, ", 2)");
    const double reach = kRouteAheadPoints * kRouteAheadSpacing;  // metres / 30 m: order one
    ego = ego + route_mlp(route.reshape({b, 2 * kRouteAheadPoints}) / reach);
  }
  auto q = ego.view({b, 1, 1, d}) + mode_embed.view({1, k, 1, d}) + point_embed.view({1, 1, p, d});
  return query_norm(q.reshape({b, k * p, d}));
}

torch::Tensor PlanningHeadImpl::decode(const torch::Tensor& q, const torch::Tensor& agent_features,
                                       const torch::Tensor& agent_centres01,
                                       const torch::Tensor& map_features,
                                       const torch::Tensor& map_centres01,
                                       const torch::Tensor& anchors,
                                       const torch::Tensor& agent_mask,
                                       const torch::Tensor& map_mask) {
  const int64_t b = q.size(0), n = q.size(1);
  const int64_t k = config_.plan_modes, p = config_.plan_points;
  const BevRange range = BevRange::of(config_);
  torch::Tensor pos;
  if (anchors.defined()) {
    TORCH_CHECK(anchors.numel() == b * n * 2, "PlanningHead: anchors must be (B, K_I, K_P, 2)");
    pos = ego_pos(range.normalize(anchors.reshape({b, n, 2})));
  } else {  // the ego sits at the origin of the ego frame
    auto origin = range.normalize(torch::zeros({1, 2}, q.options()));
    pos = ego_pos(origin).view({1, 1, -1}).expand({b, n, -1});
  }
  auto apos = agent_pos(agent_centres01);
  auto mpos = map_pos(map_centres01);
  auto x = q;
  for (const auto& layer : *layers)
    x = layer->as<PlanningLayer>()->forward(x, pos, agent_features, apos, map_features, mpos,
                                            agent_mask, map_mask);
  return head(x).view({b, k, p, 2}).cumsum(2);
}

torch::Tensor PlanningHeadImpl::forward(
    const torch::Tensor& ego_status, const torch::Tensor& target, const torch::Tensor& route,
    const torch::Tensor& agent_features, const torch::Tensor& agent_centres01,
    const torch::Tensor& map_features, const torch::Tensor& map_centres01,
    const torch::Tensor& agent_mask, const torch::Tensor& map_mask) {
  const auto q = queries(ego_status, target, route);
  if (prior.is_empty()) {
    auto plan = decode(q, agent_features, agent_centres01, map_features, map_centres01, {},
                       agent_mask, map_mask);
    return config_.route_frame ? routeFrameToEgo(plan, route) : plan;
  }
  auto base = priorPlan(ego_status, target);
  if (config_.plan_prior_frozen) base = base.detach();
  const auto anchors = config_.plan_prior_anchor ? base.detach() : torch::Tensor();
  return base + decode(q, agent_features, agent_centres01, map_features, map_centres01, anchors,
                       agent_mask, map_mask);
}

}  // namespace invd
