// InVDriver's agent detection decoder: N_O queries, learned or started at the centre heatmap's
// peaks, decode boxes (sigmoid class scores, centre, size, yaw as sin/cos, velocity) from the BEV
// by sampling cross-attention; self-attention among the queries (a small set), FFN, centre
// refinement.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

// Box code (last dim 8): x, y (metres, ego frame), log length, log width, sin yaw, cos yaw,
// vx, vy (m/s, ego frame).
constexpr int64_t kBoxCode = 8;

struct AgentDecoderOutput {
  torch::Tensor logits;     // (B, N_O, classes), sigmoid scores (no background class)
  torch::Tensor boxes;      // (B, N_O, 8), box code above
  torch::Tensor centres01;  // (B, N_O, 2) normalised centres (the last reference points)
  torch::Tensor features;   // (B, N_O, d)
  torch::Tensor pos;        // (B, N_O, d) query positional embedding
  std::vector<torch::Tensor> layer_logits, layer_boxes;
};

// Where heatmap-started queries begin (InvDriverConfig::agent_queries_from_heatmap): the N
// strongest 3x3 local maxima of the centre heatmap, strongest first (every cell of a flat plateau
// counts; where there are fewer, cells that are no maximum fill up with score 0). No gradient
// flows through them.
struct AgentSeeds {
  torch::Tensor cells;        // (B, N) long: row * Wb + col
  torch::Tensor scores;       // (B, N, 1) the heatmap's sigmoid score there, 0 off the peaks
  torch::Tensor reference01;  // (B, N, 2) normalised x, y: the cell's centre plus its box offset
};
// heatmap_logits (B, 1, Hb, Wb), boxes (B, kBevBoxCode, Hb, Wb) as BevHeadsOutput has them.
AgentSeeds heatmapSeeds(const torch::Tensor& heatmap_logits, const torch::Tensor& boxes, int64_t n);

// An additive key mask (B, 1, 1, N) over the seeded queries: 0 where the seed scores at least
// min_score, -1e9 elsewhere (as keyMaskFromLabels, gt_perception.h).
torch::Tensor seedKeyMask(const AgentSeeds& seeds, double min_score);

class AgentDecoderLayerImpl : public torch::nn::Module {
 public:
  explicit AgentDecoderLayerImpl(const InvDriverConfig& config);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& pos,
                        const torch::Tensor& reference, const torch::Tensor& bev);
  AttentionBlock self_attn{nullptr};
  BevSamplingAttention cross{nullptr};
  Ffn ffn{nullptr};
};
TORCH_MODULE(AgentDecoderLayer);

class AgentDecoderImpl : public torch::nn::Module {
 public:
  explicit AgentDecoderImpl(const InvDriverConfig& config);
  // seeds: heatmapSeeds(...) with agent_queries_from_heatmap, else ignored (may be null).
  AgentDecoderOutput forward(const torch::Tensor& bev, const AgentSeeds* seeds = nullptr);

  // Learned queries: query_embed (N_O, 2d: pos | content) and the reference layer. Heatmap
  // queries: seed_content (the BEV feature and the score -> d) and seed_pos (the point -> d).
  torch::Tensor query_embed;
  torch::nn::Linear reference{nullptr}, seed_content{nullptr};
  PositionEncoder seed_pos{nullptr};
  torch::nn::ModuleList layers{nullptr}, reg_heads{nullptr}, cls_heads{nullptr};

 private:
  InvDriverConfig config_;
};
TORCH_MODULE(AgentDecoder);

}  // namespace invd
