// InVDriver's prediction module: the motion decoder. Each agent query spawns N_I modes x N_P
// future point queries; per layer: motion-map cross-attention (to map instance features),
// intra-instance self-attention within each (agent, mode) trajectory (switchable), FFN.
// Heads: per-point displacement (summed to positions) and per-mode score.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

struct MotionDecoderOutput {
  torch::Tensor trajectories;   // (B, N_O, N_I, N_P, 2) metres, relative to the agent centre
  torch::Tensor logits;         // (B, N_O, N_I) mode scores
  torch::Tensor mode_features;  // (B, N_O, N_I, d): mean over each mode's points
};

class MotionDecoderLayerImpl : public torch::nn::Module {
 public:
  explicit MotionDecoderLayerImpl(const InvDriverConfig& config);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& pos,
                        const torch::Tensor& map_features, const torch::Tensor& map_pos,
                        const torch::Tensor& map_mask = {});
  AttentionBlock map_cross{nullptr};
  IntraAttention intra{nullptr};  // null when prediction_intra is off
  Ffn ffn{nullptr};

 private:
  int64_t points_;
};
TORCH_MODULE(MotionDecoderLayer);

class MotionDecoderImpl : public torch::nn::Module {
 public:
  explicit MotionDecoderImpl(const InvDriverConfig& config);
  // agent_features (B, N_O, d), agent_centres01 (B, N_O, 2), map_features (B, M_I, d),
  // map_centres01 (B, M_I, 2); map_mask (B, 1, 1, M_I) additive, optional (empty map slots of
  // ground-truth perception).
  MotionDecoderOutput forward(const torch::Tensor& agent_features,
                              const torch::Tensor& agent_centres01,
                              const torch::Tensor& map_features, const torch::Tensor& map_centres01,
                              const torch::Tensor& map_mask = {});

  torch::Tensor mode_embed, point_embed;  // (N_I, d), (N_P, d)
  PositionEncoder agent_pos{nullptr}, map_pos{nullptr};
  torch::nn::ModuleList layers{nullptr};
  Mlp reg_head{nullptr};
  Mlp cls_head{nullptr};

 private:
  InvDriverConfig config_;
};
TORCH_MODULE(MotionDecoder);

}  // namespace invd
