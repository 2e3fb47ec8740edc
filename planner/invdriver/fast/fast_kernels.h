// Inference kernels for shapes where LibTorch 1.13's CPU kernels are slow. Its bmm runs one BLAS
// call per matrix through the dispatcher (three tensor views each), which dominates for the
// grouped intra-instance attention's hundreds of 20x16 matrices; its softmax over the last
// dimension is 3-4x slower than max, exp and sum when that dimension is short (sampling weights,
// 4-6) or long (inter-instance scores, 100). All of them with autograd off (inference,
// evaluation); batchedMatmul also in training, its gradients through the same loop.
#pragma once

#include <torch/torch.h>

namespace invd {

// a (..., m, k) @ b (..., k, n), equal leading dimensions. Takes its own register-blocked loop
// (compiled for AVX-512, AVX2 and SSE2, chosen at load time) when both are float32 on the CPU,
// there are at least 8 matrices, k <= 128, n <= 32 and each product is at most 64^3
// multiply-adds; otherwise torch::matmul. With autograd on, such a product is a custom autograd
// function whose two gradient products take the same loop where they fit. Results and
// gradients agree with torch::matmul's to float rounding.
torch::Tensor batchedMatmul(const torch::Tensor& a, const torch::Tensor& b);

// The profiler's name of that path (profile.cpp counts its multiply-adds from the shapes).
inline constexpr const char* kSmallMatmulProfileName = "invd.batched_matmul";

// Whether batchedMatmul takes its own path for these operands with autograd off (tests,
// benchmarks); false with autograd on.
bool usesSmallMatmul(const torch::Tensor& a, const torch::Tensor& b);

// Multi-head scaled dot-product attention in one pass, for inference: per matrix n and head h,
// out[n, :, h] = softmax(scale * q[n, :, h] k[n, :, h]^T) v[n, :, h], where [.., h] is head h's
// dh = d / heads columns. q (N, Lq, d), k and v (N, Lk, d), float32 CPU, unit stride along d
// (rows may be strided, as in narrow views of one joint projection) -> contiguous (N, Lq, d).
// Each head's scores stay in a scratch block of 32 x Lk floats, and both products are the small
// register-blocked loop of batchedMatmul: none of the (N, heads, Lq, Lk) scores, nor the
// per-head transposed copies of q, k, v and out, are tensors. Autograd off only.
// With `out` given ((N, Lq, d) float32, unit stride along d, rows may be strided), the result is
// written there and `out` returned.
torch::Tensor fusedAttention(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& v,
                             int64_t heads, double scale, const torch::Tensor& out = {});

// Whether fusedAttention takes these operands: autograd off, float32 CPU, 3-D, matching sizes,
// 1 to kAttentionMaxKeys keys (small_gemm.h) and head width at most 128.
bool usesFusedAttention(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& v);

// The profiler's name of that path.
inline constexpr const char* kFusedAttentionProfileName = "invd.fused_attention";

// How many distinct threads ran at::parallel_for over `tasks` one-item tasks in this file's
// kernels (tests: at::parallel_for only spreads work where its caller is compiled with OpenMP).
int parallelForThreads(int64_t tasks);

// Softmax over the last dimension. With autograd off, for float32 CPU tensors whose last
// dimension is below 16 or above 32, computed as exp(x - max) / sum; otherwise torch::softmax.
torch::Tensor softmaxLastDim(const torch::Tensor& x);

}  // namespace invd
