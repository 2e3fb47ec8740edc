#include "planner/invdriver/model/intra_attention.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/invdriver/fast/attention_grad.h"
#include "planner/invdriver/fast/fast_kernels.h"
#include "planner/invdriver/fast/fast_linear.h"

namespace invd {
namespace {

constexpr float kNegInf = -std::numeric_limits<float>::infinity();

// Random blocking of within-instance pairs: (B, G, P, P) bool, true = blocked, never the diagonal.
torch::Tensor randomBlocks(int64_t b, int64_t g, int64_t p, double prob, torch::Device device) {
  auto blocked = torch::rand({b, g, p, p}, torch::TensorOptions().device(device)) < prob;
  auto eye = torch::eye(p, torch::TensorOptions().dtype(torch::kBool).device(device));
  return blocked.logical_and(eye.logical_not());
}

// A key mask (B or 1, 1, 1, Lk) as (B, Lk) rows; undefined for any other mask (or none).
torch::Tensor keyMaskRows(const torch::Tensor& mask, int64_t b, int64_t lk) {
  if (!mask.defined() || mask.dim() != 4 || mask.size(1) != 1 || mask.size(2) != 1 ||
      mask.size(3) != lk || (mask.size(0) != b && mask.size(0) != 1))
    return {};
  return mask.reshape({mask.size(0), lk}).expand({b, lk}).to(torch::kFloat).contiguous();
}

}  // namespace

MultiHeadAttentionImpl::MultiHeadAttentionImpl(int64_t dim, int64_t heads, double dropout)
    : dim_(dim), heads_(heads), dropout_(dropout) {
  if (dim % heads != 0) throw std::invalid_argument("attention dim must be a multiple of heads");
  q_proj = register_module("q_proj", torch::nn::Linear(dim, dim));
  k_proj = register_module("k_proj", torch::nn::Linear(dim, dim));
  v_proj = register_module("v_proj", torch::nn::Linear(dim, dim));
  out_proj = register_module("out_proj", torch::nn::Linear(dim, dim));
  for (auto* l : {&q_proj, &k_proj, &v_proj, &out_proj}) {
    torch::nn::init::xavier_uniform_((*l)->weight);
    torch::nn::init::zeros_((*l)->bias);
  }
}

torch::Tensor MultiHeadAttentionImpl::forward(const torch::Tensor& query, const torch::Tensor& key,
                                              const torch::Tensor& value,
                                              const torch::Tensor& mask) {
  const int64_t b = query.size(0), nq = query.size(1), nk = key.size(1);
  const int64_t dh = dim_ / heads_;
  if (fusedPath(query, key, value, mask)) {
    torch::Tensor q, k;
    if (key.is_same(query)) {  // self-attention: one product for both projections
      auto qk = projectQueryKey(query);
      q = qk.narrow(2, 0, dim_);
      k = qk.narrow(2, dim_, dim_);
    } else {
      q = linear(q_proj, query);
      k = linear(k_proj, key);
    }
    return linear(out_proj,
                  fusedAttention(q, k, linear(v_proj, value), heads_, 1.0 / std::sqrt(double(dh))));
  }
  // Contiguous (B, h, N, dh) operands: LibTorch's batched matmul is ~2x slower on the strided
  // views.
  auto q = (linear(q_proj, query) * (1.0 / std::sqrt(double(dh))))
               .view({b, nq, heads_, dh})
               .transpose(1, 2)
               .contiguous();
  auto k = linear(k_proj, key).view({b, nk, heads_, dh}).transpose(1, 2).contiguous();
  auto v = linear(v_proj, value).view({b, nk, heads_, dh}).transpose(1, 2).contiguous();
  if (fastKernels() && torch::GradMode::is_enabled() && !(dropout_ > 0 && is_training())) {
    // Training: one pass per matrix and head that keeps no scores (attention_grad.h).
    const auto rows = keyMaskRows(mask, b, nk);
    const auto qg = q.view({b * heads_, nq, dh}), kg = k.view({b * heads_, nk, dh}),
               vg = v.view({b * heads_, nk, dh});
    if ((rows.defined() || !mask.defined()) && usesAttentionWithGradients(qg, kg, vg, rows))
      return linear(out_proj, attentionWithGradients(qg, kg, vg, rows)
                                  .view({b, heads_, nq, dh})
                                  .transpose(1, 2)
                                  .reshape({b, nq, dim_}));
  }
  auto product = [this](const torch::Tensor& a, const torch::Tensor& b) {
    return fastKernels() ? batchedMatmul(a, b) : torch::matmul(a, b);
  };
  auto scores = product(q, k.transpose(-2, -1));
  if (mask.defined()) scores = scores + mask;
  auto attn = fastKernels() ? softmaxLastDim(scores) : torch::softmax(scores, -1);
  if (dropout_ > 0 && is_training()) attn = torch::dropout(attn, dropout_, true);
  auto out = product(attn, v).transpose(1, 2).reshape({b, nq, dim_});
  return linear(out_proj, out);
}

bool MultiHeadAttentionImpl::fusedPath(const torch::Tensor& query, const torch::Tensor& key,
                                       const torch::Tensor& value,
                                       const torch::Tensor& mask) const {
  return fastKernels() && !mask.defined() && !(dropout_ > 0 && is_training()) &&
         usesFusedAttention(query, key, value);
}

torch::Tensor MultiHeadAttentionImpl::projectQueryKey(const torch::Tensor& x) {
  auto stamp = versionStamp({q_proj->weight, k_proj->weight, q_proj->bias, k_proj->bias});
  if (stamp != qk_stamp_ || !qk_weight_.defined()) {
    qk_weight_ = torch::cat({q_proj->weight, k_proj->weight});
    qk_bias_ = torch::cat({q_proj->bias, k_proj->bias});
    qk_stamp_ = std::move(stamp);
  }
  return linearRows(x, qk_weight_, qk_bias_);
}

torch::Tensor MultiHeadAttentionImpl::forwardPerResidue(const torch::Tensor& qk,
                                                        const torch::Tensor& value,
                                                        int64_t period) {
  TORCH_CHECK(
      qk.dim() == 3 && qk.sizes() == value.sizes() && period > 0 && qk.size(1) % period == 0,
      "forwardPerResidue: qk and value (B, R, d), R a multiple of ", period);
  const int64_t b = qk.size(0), r = qk.size(1), d = qk.size(2), g = r / period;
  // Row i = member * period + residue: the residue's members are rows period apart.
  auto regroup = [&](const torch::Tensor& t) {  // (B, R, c) -> (B*period, g, c), copied
    return t.reshape({b, g, period, t.size(2)}).transpose(1, 2).reshape({b * period, g, -1});
  };
  auto residues = [&](const torch::Tensor& t, int64_t i) {  // (period, g, c) strided view
    return t[i].view({g, period, t.size(2)}).transpose(0, 1);
  };
  const auto probe = residues(qk, 0);
  if (!fusedPath(probe, probe, probe, {})) {
    const auto grouped = regroup(qk);
    return forward(grouped, grouped, regroup(value))
        .view({b, period, g, d})
        .transpose(1, 2)
        .reshape({b, r, d});
  }
  const auto joint = projectQueryKey(qk), v = linear(v_proj, value);
  auto out = torch::empty({b, r, d}, qk.options());
  const double scale = 1.0 / std::sqrt(double(dim_ / heads_));
  for (int64_t i = 0; i < b; ++i) {
    const auto both = residues(joint, i);
    fusedAttention(both.narrow(2, 0, dim_), both.narrow(2, dim_, dim_), residues(v, i), heads_,
                   scale, residues(out, i));
  }
  return linear(out_proj, out);
}

torch::Tensor blockDiagonalMask(int64_t groups, int64_t group_size,
                                const torch::TensorOptions& options) {
  auto id =
      torch::arange(groups * group_size, options.dtype(torch::kLong)).floor_divide(group_size);
  auto same = id.unsqueeze(1) == id.unsqueeze(0);
  return torch::zeros({groups * group_size, groups * group_size}, options)
      .masked_fill(same.logical_not(), kNegInf);
}

IntraAttentionImpl::IntraAttentionImpl(const IntraAttentionOptions& options) : options_(options) {
  attn = register_module("attn", MultiHeadAttention(options.dim, options.heads, options.dropout));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({options.dim})));
}

torch::Tensor IntraAttentionImpl::forward(const torch::Tensor& x, int64_t group_size,
                                          const torch::Tensor& pos) {
  TORCH_CHECK(x.dim() == 3, "IntraAttention: x must be (B, G*P, d)");
  const int64_t b = x.size(0), n = x.size(1), d = x.size(2);
  TORCH_CHECK(group_size > 0 && n % group_size == 0, "IntraAttention: ", n,
              " queries are not a multiple of the group size ", group_size);
  const int64_t g = n / group_size, p = group_size;
  const auto qk = pos.defined() ? x + pos : x;
  const bool block = is_training() && options_.block_prob > 0;
  const auto blocked =
      block ? randomBlocks(b, g, p, options_.block_prob, x.device()) : torch::Tensor();
  torch::Tensor out;
  if (options_.mode == AttentionMode::grouped) {
    torch::Tensor mask;
    if (block)
      mask = torch::zeros({b * g, 1, p, p}, x.options())
                 .masked_fill(blocked.view({b * g, 1, p, p}), kNegInf);
    auto qg = qk.reshape({b * g, p, d});
    out = attn(qg, qg, x.reshape({b * g, p, d}), mask).view({b, n, d});
  } else {
    torch::Tensor mask;
    if (options_.mode == AttentionMode::dense_masked) mask = blockDiagonalMask(g, p, x.options());
    if (block) {
      // Place each group's random blocks on its diagonal block of the (G*P, G*P) matrix.
      auto eye_g = torch::eye(g, torch::TensorOptions().dtype(torch::kBool).device(x.device()));
      auto big =
          blocked.unsqueeze(3).logical_and(eye_g.view({1, g, 1, g, 1})).reshape({b, 1, n, n});
      auto extra = torch::zeros({b, 1, n, n}, x.options()).masked_fill(big, kNegInf);
      mask = mask.defined() ? mask + extra : extra;
    }
    out = attn(qk, qk, x, mask);
  }
  return addNorm(norm, x, out);
}

}  // namespace invd
