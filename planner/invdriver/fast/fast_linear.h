// Linear layers for inference on many rows of a narrow width (the decoders' 2,000 map queries of
// 64 channels): LibTorch 1.13 hands x W^T to OpenBLAS, whose packing and threading dominate when
// the inner dimension is 64-128 and reach about half its large-matrix speed here.
#pragma once

#include <torch/torch.h>

namespace invd {

// y = x W^T + b, then ReLU when `relu`: x (..., K), weight (N, K), bias (N) or undefined. Takes
// its own register-blocked loop (compiled per instruction set, per_isa.h) on LibTorch's threads
// when autograd is off, all are float32 on the CPU, x has unit stride along K and its leading
// dimensions flatten to rows without a copy, there are at least 64 rows, K <= 512 and
// 16 <= N <= 512;
// otherwise torch::linear (and relu). Each output sums its K products in order, from the bias,
// so results agree with LibTorch's to float rounding.
torch::Tensor linearRows(const torch::Tensor& x, const torch::Tensor& weight,
                         const torch::Tensor& bias, bool relu = false);

// The same with a Linear module's weight and bias.
torch::Tensor linearRows(const torch::Tensor& x, const torch::nn::LinearImpl& layer,
                         bool relu = false);

// Whether linearRows takes its own loop for these operands (tests, the profiler).
bool usesFastLinear(const torch::Tensor& x, const torch::Tensor& weight);

// The profiler's name of that path (profile.cpp counts its multiply-adds from the shapes).
inline constexpr const char* kFastLinearProfileName = "invd.linear_rows";

}  // namespace invd
