// InVDriver's perception module: the vectorized map decoder. Hybrid instance x point queries
// (M_I * M_P), intra-instance query initialisation, and per layer: inter-instance self-attention
// per point index -> BEV sampling cross-attention at each point's reference -> intra-instance
// self-attention (switchable) -> FFN, with iterative reference refinement.
#pragma once

#include <torch/torch.h>

#include <utility>
#include <vector>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

struct MapDecoderOutput {
  torch::Tensor points;             // (B, M_I, M_P, 2) normalised [0, 1] over (x, y) of the range
  torch::Tensor logits;             // (B, M_I, classes), sigmoid scores
  torch::Tensor features;           // (B, M_I * M_P, d) point query features
  torch::Tensor instance_features;  // (B, M_I, d): mean over each instance's points
  std::vector<torch::Tensor> layer_points, layer_logits;  // per decoder layer (deep supervision)
};

class MapDecoderLayerImpl : public torch::nn::Module {
 public:
  explicit MapDecoderLayerImpl(const InvDriverConfig& config);
  // x, pos (B, M_I*M_P, d), reference (B, M_I*M_P, 2) in [0, 1], bev (B, d, Hb, Wb).
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& pos,
                        const torch::Tensor& reference, const torch::Tensor& bev);
  AttentionBlock inter{nullptr};
  BevSamplingAttention cross{nullptr};
  IntraAttention intra{nullptr};  // null when perception_intra is off
  Ffn ffn{nullptr};

 private:
  int64_t points_;
};
TORCH_MODULE(MapDecoderLayer);

class MapDecoderImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  explicit MapDecoderImpl(const InvDriverConfig& config);
  MapDecoderOutput forward(const torch::Tensor& bev);
  // With the switch on (the default; FastKernelSwitch), outside training and without autograd,
  // the query initialisation, which depends on the parameters only, is computed once and reused
  // until a parameter changes.

  torch::Tensor instance_embed, point_embed;  // (M_I, 2d), (M_I * M_P, 2d): pos | content
  torch::nn::Linear reference{nullptr};
  IntraAttention query_init{nullptr};  // null when perception_intra is off
  torch::nn::ModuleList layers{nullptr}, reg_heads{nullptr}, cls_heads{nullptr};

 private:
  // The content queries after the intra-instance initialisation, and the references: x, pos
  // (B, M_I*M_P, d) -> (B, M_I*M_P, d), (B, M_I*M_P, 2).
  std::pair<torch::Tensor, torch::Tensor> initialQueries(const torch::Tensor& x,
                                                         const torch::Tensor& pos);
  std::vector<int64_t> parameterStamp();

  InvDriverConfig config_;
  std::vector<int64_t> cache_stamp_;
  torch::Tensor cached_x_, cached_ref_;
};
TORCH_MODULE(MapDecoder);

}  // namespace invd
