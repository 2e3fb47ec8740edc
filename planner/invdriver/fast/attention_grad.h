// Scaled dot-product attention for training, forward and backward in one pass per (matrix, head)
// that never stores the scores (FlashAttention's recomputation, on the CPU): LibTorch 1.13 runs
// the decoders' many small attentions as one BLAS call per matrix and materialises every score,
// probability and their gradients, which made them most of a training step on cached features.
#pragma once

#include <torch/torch.h>

namespace invd {

// out[g] = softmax(q[g] k[g]^T + mask[g / (G / M)]) v[g] for each of the G matrices, with
// gradients for q, k and v (none for the mask). q (G, Lq, dh) already scaled, k and v (G, Lk, dh);
// key_mask undefined or additive (M, Lk) with M dividing G (a batch's key mask shared by its
// heads). Backward recomputes each block's probabilities from each row's saved maximum and sum.
// Results and gradients agree with torch's softmax and matmul to float rounding.
torch::Tensor attentionWithGradients(const torch::Tensor& q, const torch::Tensor& k,
                                     const torch::Tensor& v, const torch::Tensor& key_mask = {});

// Whether attentionWithGradients takes these operands: float32 CPU, 3-D, matching sizes, 1 to
// kAttentionMaxKeys keys (small_gemm.h), head width at most 128, the mask (M, Lk) with M dividing
// G.
bool usesAttentionWithGradients(const torch::Tensor& q, const torch::Tensor& k,
                                const torch::Tensor& v, const torch::Tensor& key_mask = {});

// The profiler's names of its two passes.
inline constexpr const char* kAttentionForwardProfileName = "invd.attention_forward";
inline constexpr const char* kAttentionBackwardProfileName = "invd.attention_backward";

}  // namespace invd
