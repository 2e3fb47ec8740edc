// Normalisations fused for inference. GroupNorm followed by ReLU (after an optional residual) on
// channels-last activations: the backbone's and the BEV refinement's convolution blocks end this
// way, and each of LibTorch's three steps is a pass over the activation (its channels-last
// GroupNorm is slow). The residual add and LayerNorm that end every attention block and FFN of the
// decoders: two LibTorch operators and passes over rows of 64 floats, where one will do.
#pragma once

#include <torch/torch.h>

namespace invd {

// relu(residual + group_norm(x, groups, weight, bias, eps)), residual optional (undefined). One
// pass for the statistics and one for the output when autograd is off, x is a float32 CPU
// (N, C, H, W) tensor contiguous channels last, and residual (if any) matches it; otherwise
// LibTorch's group_norm, add and relu, as the modules compute it. Statistics are summed in
// double, so results agree with LibTorch's to float rounding.
torch::Tensor groupNormRelu(const torch::Tensor& x, int64_t groups, const torch::Tensor& weight,
                            const torch::Tensor& bias, double eps,
                            const torch::Tensor& residual = torch::Tensor());

// The same with a GroupNorm module's groups, affine parameters and eps.
torch::Tensor groupNormRelu(const torch::Tensor& x, const torch::nn::GroupNormImpl& norm,
                            const torch::Tensor& residual = torch::Tensor());

// Whether groupNormRelu takes its fused pass for these operands (tests).
bool usesFusedGroupNorm(const torch::Tensor& x, const torch::Tensor& residual);

// layer_norm(x + y) over the last dimension of d: one pass per row when autograd is off and x and
// y are float32 CPU tensors of the same sizes, contiguous, with d <= 1024; otherwise LibTorch's
// add and layer_norm. Moments in float over the row, as LibTorch's; results agree to rounding.
torch::Tensor residualLayerNorm(const torch::Tensor& x, const torch::Tensor& y,
                                const torch::Tensor& weight, const torch::Tensor& bias, double eps);

// The same with a LayerNorm module's affine parameters and eps; LibTorch's when the module
// normalises more than one dimension.
torch::Tensor residualLayerNorm(const torch::Tensor& x, const torch::Tensor& y,
                                const torch::nn::LayerNormImpl& norm);

// The profiler's name of that pass.
inline constexpr const char* kResidualLayerNormProfileName = "invd.residual_layer_norm";

// Whether residualLayerNorm takes its fused pass for these operands (tests).
bool usesFusedLayerNorm(const torch::Tensor& x, const torch::Tensor& y);

}  // namespace invd
