// Building blocks shared by InVDriver's modules: FFN, attention blocks, BEV sampling
// cross-attention (deformable-style, a few learned offsets around a reference point), position
// encodings and small helpers.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/fast/kernel_switch.h"
#include "planner/invdriver/model/intra_attention.h"

namespace invd {

// x -> LayerNorm(x + W2 relu(W1 x)).
class FfnImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  FfnImpl(int64_t dim, int64_t hidden, double dropout = 0.0);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Linear fc1{nullptr}, fc2{nullptr};
  torch::nn::LayerNorm norm{nullptr};

 private:
  double dropout_;
};
TORCH_MODULE(Ffn);

// Dense attention + residual + LayerNorm: LN(q + MHA(q + q_pos, kv + kv_pos, kv)). Used for
// cross-attention and for self-attention over small sets (pass the same tensor twice).
class AttentionBlockImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  AttentionBlockImpl(int64_t dim, int64_t heads, double dropout = 0.0);
  torch::Tensor forward(const torch::Tensor& q, const torch::Tensor& q_pos, const torch::Tensor& kv,
                        const torch::Tensor& kv_pos, const torch::Tensor& mask = {});
  // Self-attention among the rows of x (B, R, d) that share their index modulo `period`
  // (MultiHeadAttention::forwardPerResidue): LN(x + MHA(x + pos, x + pos, x)) per residue.
  torch::Tensor forwardPerResidue(const torch::Tensor& x, const torch::Tensor& pos, int64_t period);
  MultiHeadAttention attn{nullptr};
  torch::nn::LayerNorm norm{nullptr};
};
TORCH_MODULE(AttentionBlock);

// Cross-attention from queries to a BEV map by bilinear sampling: per head, `points` learned
// offsets (in BEV cells) around each query's reference point, softmax weights from the query.
// LN(query + out). Reference points are normalised to [0, 1] over (x, y) of the perception
// range; the map is (B, d, H = y cells, W = x cells).
class BevSamplingAttentionImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  BevSamplingAttentionImpl(int64_t dim, int64_t heads, int64_t points);
  torch::Tensor forward(const torch::Tensor& query, const torch::Tensor& query_pos,
                        const torch::Tensor& reference, const torch::Tensor& bev);
  // The switch off: torch::grid_sampler and torch::softmax instead of sampleAroundReferences
  // (fast_sampling.h) without autograd (the A/B baseline).
  torch::nn::Linear offsets{nullptr}, weights{nullptr}, value_proj{nullptr}, out_proj{nullptr};
  torch::nn::LayerNorm norm{nullptr};

 private:
  int64_t dim_, heads_, points_;
};
TORCH_MODULE(BevSamplingAttention);

// The convolutional residual block of the backbone and the BEV refinement: conv3x3-GN-ReLU-
// conv3x3-GN, + identity, ReLU (GroupNorm of min(8, c) groups, or fewer to divide c). Each
// GN-ReLU is fused on channels-last input without autograd (groupNormRelu, fast_norm.h).
class ConvResBlockImpl : public torch::nn::Module {
 public:
  explicit ConvResBlockImpl(int64_t channels);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
  torch::nn::GroupNorm gn1{nullptr}, gn2{nullptr};
};
TORCH_MODULE(ConvResBlock);

// GroupNorm of min(8, channels) groups, or the largest count below that divides the channels.
torch::nn::GroupNorm groupNorm(int64_t channels);

// 3x3 convolution, padding 1, no bias.
torch::nn::Conv2d conv3x3(int64_t in, int64_t out, int64_t stride = 1);

// Linear -> ReLU -> Linear.
class MlpImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  MlpImpl(int64_t in, int64_t hidden, int64_t out);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Linear fc1{nullptr}, fc2{nullptr};
};
TORCH_MODULE(Mlp);

// Sine encoding of normalised 2-D positions (..., 2) -> (..., 4 * num_freqs), then an MLP to d.
class PositionEncoderImpl : public torch::nn::Module {
 public:
  PositionEncoderImpl(int64_t dim, int64_t num_freqs = 8);
  torch::Tensor forward(const torch::Tensor& pos01);
  Mlp mlp{nullptr};

 private:
  int64_t num_freqs_;
};
TORCH_MODULE(PositionEncoder);

torch::Tensor sineEncoding(const torch::Tensor& pos01, int64_t num_freqs);
torch::Tensor inverseSigmoid(const torch::Tensor& x, double eps = 1e-5);

// The perception range as a small helper: metres <-> [0, 1].
struct BevRange {
  double x_min, x_max, y_min, y_max;
  static BevRange of(const InvDriverConfig& c) {
    return {c.range_x_min, c.range_x_max, c.range_y_min, c.range_y_max};
  }
  torch::Tensor normalize(const torch::Tensor& xy) const;   // (..., 2) metres -> [0, 1]
  torch::Tensor denormalize(const torch::Tensor& n) const;  // (..., 2) [0, 1] -> metres
};

// The per-module intra attention options from the model config.
IntraAttentionOptions intraOptions(const InvDriverConfig& c);

}  // namespace invd
