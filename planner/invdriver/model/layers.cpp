#include "planner/invdriver/model/layers.h"

#include <algorithm>
#include <cmath>

#include "planner/invdriver/fast/fast_kernels.h"
#include "planner/invdriver/fast/fast_norm.h"
#include "planner/invdriver/fast/fast_sampling.h"

namespace invd {

FfnImpl::FfnImpl(int64_t dim, int64_t hidden, double dropout) : dropout_(dropout) {
  fc1 = register_module("fc1", torch::nn::Linear(dim, hidden));
  fc2 = register_module("fc2", torch::nn::Linear(hidden, dim));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
}

torch::Tensor FfnImpl::forward(const torch::Tensor& x) {
  auto h = linear(fc1, x, /*relu=*/true);
  if (dropout_ > 0 && is_training()) h = torch::dropout(h, dropout_, true);
  return addNorm(norm, x, linear(fc2, h));
}

AttentionBlockImpl::AttentionBlockImpl(int64_t dim, int64_t heads, double dropout) {
  attn = register_module("attn", MultiHeadAttention(dim, heads, dropout));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
}

torch::Tensor AttentionBlockImpl::forward(const torch::Tensor& q, const torch::Tensor& q_pos,
                                          const torch::Tensor& kv, const torch::Tensor& kv_pos,
                                          const torch::Tensor& mask) {
  auto qq = q_pos.defined() ? q + q_pos : q;
  // Self-attention keeps one tensor for queries and keys (the fused path projects it once).
  auto kk = kv.is_same(q) && kv_pos.is_same(q_pos) ? qq : kv_pos.defined() ? kv + kv_pos : kv;
  return addNorm(norm, q, attn(qq, kk, kv, mask));
}

torch::Tensor AttentionBlockImpl::forwardPerResidue(const torch::Tensor& x,
                                                    const torch::Tensor& pos, int64_t period) {
  return addNorm(norm, x, attn->forwardPerResidue(pos.defined() ? x + pos : x, x, period));
}

BevSamplingAttentionImpl::BevSamplingAttentionImpl(int64_t dim, int64_t heads, int64_t points)
    : dim_(dim), heads_(heads), points_(points) {
  offsets = register_module("offsets", torch::nn::Linear(dim, heads * points * 2));
  weights = register_module("weights", torch::nn::Linear(dim, heads * points));
  value_proj = register_module("value_proj", torch::nn::Linear(dim, dim));
  out_proj = register_module("out_proj", torch::nn::Linear(dim, dim));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
  // Deformable-DETR initialisation: offsets start on rings around the reference point, one
  // direction per head, radius growing with the point index.
  torch::NoGradGuard no_grad;
  offsets->weight.zero_();
  auto bias = torch::zeros({heads, points, 2});
  for (int64_t h = 0; h < heads; ++h) {
    const double a = 2.0 * M_PI * double(h) / double(heads);
    for (int64_t k = 0; k < points; ++k) {
      bias[h][k][0] = std::cos(a) * double(k + 1);
      bias[h][k][1] = std::sin(a) * double(k + 1);
    }
  }
  offsets->bias.copy_(bias.view({-1}));
  weights->weight.zero_();
  weights->bias.zero_();
  torch::nn::init::xavier_uniform_(value_proj->weight);
  value_proj->bias.zero_();
  torch::nn::init::xavier_uniform_(out_proj->weight);
  out_proj->bias.zero_();
}

torch::Tensor BevSamplingAttentionImpl::forward(const torch::Tensor& query,
                                                const torch::Tensor& query_pos,
                                                const torch::Tensor& reference,
                                                const torch::Tensor& bev) {
  const int64_t b = query.size(0), n = query.size(1);
  const int64_t hb = bev.size(2), wb = bev.size(3), dh = dim_ / heads_;
  auto q = query_pos.defined() ? query + query_pos : query;
  auto per_cell = linear(value_proj, bev.flatten(2).transpose(1, 2))  // (B, H*W, d)
                      .view({b, hb, wb, heads_, dh});
  if (fastInference(query)) {
    // One pass from the raw offsets and logits to the (B, N, d) sums (fast_sampling.h).
    auto out = sampleAroundReferences(per_cell.view({b, hb, wb, dim_}), linear(offsets, q),
                                      linear(weights, q), reference, heads_);
    return addNorm(norm, query, linear(out_proj, out));
  }
  auto off = offsets(q).view({b, n, heads_, points_, 2});
  auto scale = torch::tensor({1.0 / double(wb), 1.0 / double(hb)}, query.options());
  auto loc = reference.view({b, n, 1, 1, 2}) + off * scale;  // [0, 1]
  auto grid = (loc * 2 - 1).permute({0, 2, 1, 3, 4}).reshape({b * heads_, n, points_, 2});
  auto logits = weights(q).view({b, n, heads_, points_});
  // Values per head: (B*h, dh, H, W).
  auto value = per_cell.permute({0, 3, 4, 1, 2}).reshape({b * heads_, dh, hb, wb});
  auto sampled = torch::grid_sampler(value, grid, /*bilinear*/ 0, /*zeros*/ 0,
                                     /*align_corners=*/false);  // (B*h, dh, N, K)
  auto w = torch::softmax(logits, -1).permute({0, 2, 1, 3}).reshape({b * heads_, 1, n, points_});
  auto sum = (sampled * w).sum(-1);  // (B*h, dh, N)
  auto out = sum.view({b, heads_ * dh, n}).transpose(1, 2);
  return norm(query + out_proj(out));
}

torch::nn::GroupNorm groupNorm(int64_t channels) {
  int64_t groups = std::min<int64_t>(8, channels);
  while (channels % groups != 0) --groups;
  return torch::nn::GroupNorm(torch::nn::GroupNormOptions(groups, channels));
}

torch::nn::Conv2d conv3x3(int64_t in, int64_t out, int64_t stride) {
  return torch::nn::Conv2d(
      torch::nn::Conv2dOptions(in, out, 3).stride(stride).padding(1).bias(false));
}

ConvResBlockImpl::ConvResBlockImpl(int64_t c) {
  conv1 = register_module("conv1", conv3x3(c, c));
  gn1 = register_module("gn1", groupNorm(c));
  conv2 = register_module("conv2", conv3x3(c, c));
  gn2 = register_module("gn2", groupNorm(c));
}

torch::Tensor ConvResBlockImpl::forward(const torch::Tensor& x) {
  auto h = groupNormRelu(conv1(x), *gn1);
  return groupNormRelu(conv2(h), *gn2, x);
}

MlpImpl::MlpImpl(int64_t in, int64_t hidden, int64_t out) {
  fc1 = register_module("fc1", torch::nn::Linear(in, hidden));
  fc2 = register_module("fc2", torch::nn::Linear(hidden, out));
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) {
  return linear(fc2, linear(fc1, x, /*relu=*/true));
}

torch::Tensor sineEncoding(const torch::Tensor& pos01, int64_t num_freqs) {
  auto freqs = torch::pow(2.0, torch::arange(num_freqs, pos01.options())) * M_PI;  // (F)
  auto p = pos01.unsqueeze(-1) * freqs;                                            // (..., 2, F)
  auto enc = torch::cat({p.sin(), p.cos()}, -1);
  return enc.flatten(-2);  // (..., 4F)
}

PositionEncoderImpl::PositionEncoderImpl(int64_t dim, int64_t num_freqs) : num_freqs_(num_freqs) {
  mlp = register_module("mlp", Mlp(4 * num_freqs, dim, dim));
}

torch::Tensor PositionEncoderImpl::forward(const torch::Tensor& pos01) {
  return mlp(sineEncoding(pos01, num_freqs_));
}

torch::Tensor inverseSigmoid(const torch::Tensor& x, double eps) {
  auto c = x.clamp(0, 1);
  return torch::log(c.clamp_min(eps) / (1 - c).clamp_min(eps));
}

torch::Tensor BevRange::normalize(const torch::Tensor& xy) const {
  auto lo = torch::tensor({x_min, y_min}, xy.options());
  auto span = torch::tensor({x_max - x_min, y_max - y_min}, xy.options());
  return (xy - lo) / span;
}

torch::Tensor BevRange::denormalize(const torch::Tensor& n) const {
  auto lo = torch::tensor({x_min, y_min}, n.options());
  auto span = torch::tensor({x_max - x_min, y_max - y_min}, n.options());
  return n * span + lo;
}

IntraAttentionOptions intraOptions(const InvDriverConfig& c) {
  IntraAttentionOptions o;
  o.dim = c.embed_dim;
  o.heads = c.num_heads;
  o.mode = c.attention_mode;
  o.block_prob = c.intra_block_prob;
  o.dropout = c.dropout;
  return o;
}

}  // namespace invd
