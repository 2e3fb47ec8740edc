// InVDriver's planning module: K_I modes (commands right, left, straight) x K_P ego point queries
// from a learned ego query, the ego status, the navigation target point and mode/point
// embeddings (status and target each switchable); per layer: ego-agent
// cross-attention, ego-map cross-attention, intra-instance self-attention per mode
// (switchable), FFN. Head: per-step displacements summed to positions (with route_frame, to arc
// length and offset along the route ahead, model/route_frame.h), added to an ego-MLP prior per
// mode when plan_prior is on.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

class PlanningLayerImpl : public torch::nn::Module {
 public:
  explicit PlanningLayerImpl(const InvDriverConfig& config);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& pos,
                        const torch::Tensor& agents, const torch::Tensor& agent_pos,
                        const torch::Tensor& map, const torch::Tensor& map_pos,
                        const torch::Tensor& agent_mask = {}, const torch::Tensor& map_mask = {});
  AttentionBlock agent_cross{nullptr}, map_cross{nullptr};
  IntraAttention intra{nullptr};  // null when planning_intra is off
  Ffn ffn{nullptr};

 private:
  int64_t points_;
};
TORCH_MODULE(PlanningLayer);

class PlanningHeadImpl : public torch::nn::Module {
 public:
  explicit PlanningHeadImpl(const InvDriverConfig& config);
  // The ego point queries before the decoder layers: (B, K_I * K_P, d). target is undefined
  // unless the config's navigation uses the target point, route (B, 6, 2) ego-frame metres
  // unless the config has route_points.
  torch::Tensor queries(const torch::Tensor& ego_status, const torch::Tensor& target,
                        const torch::Tensor& route = {});
  // ego_status (B, 3): speed (m/s), acceleration (m/s^2), yaw rate (rad/s) (ignored when the
  // config's ego_status is off); target (B, 2) ego-frame metres or undefined; route as in
  // queries(); agent_features
  // (B, N_O, d) with centres (B, N_O, 2) in [0, 1]; map_features (B, M_I, d) with centres
  // (B, M_I, 2) -> plan (B, K_I, K_P, 2) ego-frame positions in metres. The masks (B, 1, 1, N)
  // are additive and optional: the empty slots of ground-truth perception.
  torch::Tensor forward(const torch::Tensor& ego_status, const torch::Tensor& target,
                        const torch::Tensor& route, const torch::Tensor& agent_features,
                        const torch::Tensor& agent_centres01, const torch::Tensor& map_features,
                        const torch::Tensor& map_centres01, const torch::Tensor& agent_mask = {},
                        const torch::Tensor& map_mask = {});
  // The decoder on given queries (for tests of the layers): (B, K_I*K_P, d) -> plan. anchors
  // (B, K_I, K_P, 2) ego-frame metres place each query's positional encoding; undefined: all
  // at the ego origin.
  torch::Tensor decode(const torch::Tensor& queries, const torch::Tensor& agent_features,
                       const torch::Tensor& agent_centres01, const torch::Tensor& map_features,
                       const torch::Tensor& map_centres01,
                       const torch::Tensor& anchors = torch::Tensor(),
                       const torch::Tensor& agent_mask = {}, const torch::Tensor& map_mask = {});

  // The prior's trajectory per mode (B, K_I, K_P, 2); plan_prior only.
  torch::Tensor priorPlan(const torch::Tensor& ego_status, const torch::Tensor& target);

  torch::Tensor ego_query, mode_embed, point_embed;  // (1, d), (K_I, d), (K_P, d)
  Mlp status_mlp{nullptr};                           // null when ego_status is off
  Mlp target_mlp{nullptr};                           // null unless navigation uses the target point
  Mlp route_mlp{nullptr};                            // null unless route_points
  torch::nn::LayerNorm query_norm{nullptr};
  PositionEncoder ego_pos{nullptr}, agent_pos{nullptr}, map_pos{nullptr};
  torch::nn::ModuleList layers{nullptr};
  Mlp head{nullptr};
  EgoMlp prior{nullptr};  // null unless plan_prior

 private:
  InvDriverConfig config_;
};
TORCH_MODULE(PlanningHead);

// The ego-MLP architecture of the plan prior for a config.
EgoMlpConfig planPriorConfig(const InvDriverConfig& config);

}  // namespace invd
