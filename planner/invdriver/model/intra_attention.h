// Multi-head attention written with plain torch ops, and the intra-instance self-attention layer
// (grouped / dense_masked / full over the same parameters) that InVDriver adds to every module.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "planner/invdriver/fast/kernel_switch.h"
#include "planner/invdriver/model/config.h"

namespace invd {

// Scaled dot-product multi-head attention with q/k/v/out projections. `mask` is additive (0 or
// -inf) and broadcasts to (B, heads, Nq, Nk); LibTorch's bool-mask pitfall does not apply here.
class MultiHeadAttentionImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  MultiHeadAttentionImpl(int64_t dim, int64_t heads, double dropout = 0.0);
  // query (B, Nq, d), key and value (B, Nk, d) -> (B, Nq, d).
  torch::Tensor forward(const torch::Tensor& query, const torch::Tensor& key,
                        const torch::Tensor& value, const torch::Tensor& mask = {});
  // Self-attention among the rows that share their index modulo `period`: queries and keys from
  // qk, values from value, both (B, R, d) with R a multiple of period. Rows i and j attend each
  // other iff i % period == j % period (the map decoder's instances, per point index). Equals
  // forward() on the (B*period, R/period, d) regrouped rows, regrouped back; on the fused
  // inference path (fusedAttention) without those copies.
  torch::Tensor forwardPerResidue(const torch::Tensor& qk, const torch::Tensor& value,
                                  int64_t period);

  int64_t dim() const { return dim_; }
  int64_t heads() const { return heads_; }
  // The switch (FastKernelSwitch) off: LibTorch's linear, matmul and softmax even where
  // linearRows, fusedAttention, batchedMatmul and softmaxLastDim would take their faster paths.

  torch::nn::Linear q_proj{nullptr}, k_proj{nullptr}, v_proj{nullptr}, out_proj{nullptr};

 private:
  bool fusedPath(const torch::Tensor& query, const torch::Tensor& key, const torch::Tensor& value,
                 const torch::Tensor& mask) const;
  // (B, N, 2d): the q and k projections of one input in one product. The joint weights are
  // concatenated once and again only when a projection's parameters change.
  torch::Tensor projectQueryKey(const torch::Tensor& x);
  int64_t dim_, heads_;
  double dropout_;
  torch::Tensor qk_weight_, qk_bias_;
  std::vector<int64_t> qk_stamp_;
};
TORCH_MODULE(MultiHeadAttention);

struct IntraAttentionOptions {
  int64_t dim = 64;
  int64_t heads = 4;
  AttentionMode mode = AttentionMode::grouped;
  double block_prob = 0.0;  // training only: share of within-instance pairs blocked (not diagonal)
  double dropout = 0.0;
};

// Self-attention among the points of each instance, then residual + LayerNorm:
//   grouped:      (B, G*P, d) -> (B*G, P, d), attend inside each group (default, fast);
//   dense_masked: one attention over all G*P queries with -inf off the diagonal blocks (reference);
//   full:         one attention over all G*P queries, no mask (the paper's unmasked ablation).
class IntraAttentionImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  explicit IntraAttentionImpl(const IntraAttentionOptions& options);
  // x (B, G*P, d) with instance g's points at rows g*P .. g*P+P-1; pos (same shape, optional) is
  // added to queries and keys.
  torch::Tensor forward(const torch::Tensor& x, int64_t group_size, const torch::Tensor& pos = {});

  AttentionMode mode() const { return options_.mode; }
  void setMode(AttentionMode m) { options_.mode = m; }
  void setBlockProb(double p) { options_.block_prob = p; }

  MultiHeadAttention attn{nullptr};
  torch::nn::LayerNorm norm{nullptr};

 private:
  IntraAttentionOptions options_;
};
TORCH_MODULE(IntraAttention);

// (G*P, G*P) additive mask: 0 inside the diagonal P x P blocks, -inf elsewhere.
torch::Tensor blockDiagonalMask(int64_t groups, int64_t group_size,
                                const torch::TensorOptions& options = torch::kFloat);

}  // namespace invd
