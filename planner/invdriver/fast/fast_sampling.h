// Bilinear sampling kernels of the planner's inference, fused: BEV sampling cross-attention and
// the BEV encoder's lifting of the cameras. Each sums weighted samples in one pass, without
// LibTorch's (N, C, Q, K) grid_sampler intermediate and the copies around it. Float32 CPU
// tensors with autograd off only (they throw otherwise); grid_sampler's conventions: x then y in
// [-1, 1], align_corners false, zeros outside.
#pragma once

#include <torch/torch.h>

namespace invd {

// BEV lifting: out[b, q, :] = sum over views s and points p of weights[b, q, s, p] *
// bilinear(value[b * S + s], grid[b * S + s, q, p]). value (B*S, H, W, C) channels last, grid
// (B*S, Q, P, 2), weights (B, Q, S, P) -> (B, Q, C). Points of weight 0 are skipped.
torch::Tensor liftToQueries(const torch::Tensor& value, const torch::Tensor& grid,
                            const torch::Tensor& weights);

// BEV sampling attention's core for a batch of queries: per query i and head, softmax the K
// logits[i, head*K .. (head+1)*K), and add each weight times the bilinear sample of value's
// head channels at reference[i] + offsets[i, head, k] cells (x then y; moved by 1 / W and 1 / H
// per cell, then mapped to [-1, 1]). value (B, H, W, C) channels last, offsets (B, N,
// heads*K*2), logits (B, N, heads*K), reference (B, N, 2) in [0, 1] -> (B, N, C), each head's
// C / heads channels in order.
torch::Tensor sampleAroundReferences(const torch::Tensor& value, const torch::Tensor& offsets,
                                     const torch::Tensor& logits, const torch::Tensor& reference,
                                     int64_t heads);

}  // namespace invd
