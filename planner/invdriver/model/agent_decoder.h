// InVDriver's agent detection decoder: N_O queries with learned reference points decode boxes
// (sigmoid class scores, centre, size, yaw as sin/cos, velocity) from the BEV by sampling
// cross-attention; self-attention among the queries (a small set), FFN, centre refinement.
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
  AgentDecoderOutput forward(const torch::Tensor& bev);

  torch::Tensor query_embed;  // (N_O, 2d): pos | content
  torch::nn::Linear reference{nullptr};
  torch::nn::ModuleList layers{nullptr}, reg_heads{nullptr}, cls_heads{nullptr};

 private:
  InvDriverConfig config_;
};
TORCH_MODULE(AgentDecoder);

}  // namespace invd
