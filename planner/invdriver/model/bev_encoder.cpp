#include "planner/invdriver/model/bev_encoder.h"

#include <algorithm>

#include "planner/invdriver/fast/fast_sampling.h"
#include "planner/invdriver/model/depth_head.h"

namespace invd {

BevLayerImpl::BevLayerImpl(const InvDriverConfig& c)
    : cams_(c.num_cameras),
      heights_(int64_t(c.pillar_heights.size())),
      size_x_(c.bev_size_x),
      size_y_(c.bev_size_y) {
  const int64_t d = c.embed_dim;
  weights = register_module("weights", torch::nn::Linear(d, cams_ * heights_));
  value_proj = register_module("value_proj", torch::nn::Linear(d, d));
  out_proj = register_module("out_proj", torch::nn::Linear(d, d));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  torch::nn::Sequential seq;
  for (int i = 0; i < c.bev_conv_blocks; ++i) seq->push_back(ConvResBlock(d));
  refine = register_module("refine", seq);
  ffn = register_module("ffn", Ffn(d, c.ffn_dim, c.dropout));
  torch::NoGradGuard no_grad;
  weights->weight.zero_();  // start from the plain mean over valid (camera, height) points
  weights->bias.zero_();
}

torch::Tensor BevLayerImpl::forward(const torch::Tensor& q, const torch::Tensor& pos,
                                    const torch::Tensor& value, const BevVisibility& vis,
                                    const torch::Tensor& depth_factor) {
  const int64_t b = q.size(0), n = q.size(1), d = q.size(2);
  auto v = linear(value_proj, value.permute({0, 2, 3, 1}));  // (B*C, Hf, Wf, d)
  // Learned per-camera/per-height weights, softmax over the valid points only; a cell no camera
  // sees gets zero.
  auto logits = linear(weights, q + pos).view({b, n, cams_, heights_});
  logits = logits.masked_fill(vis.valid.logical_not(), -1e4);
  auto w = torch::softmax(logits.flatten(2), -1).view({b, n, cams_, heights_});
  if (depth_factor.defined()) w = w * depth_factor;
  auto x = addNorm(norm, q, linear(out_proj, lift(v, w, vis)));
  // Convolutional refinement on the grid.
  if (!refine->is_empty()) {
    // Channels last on the fast path: the (B, N, d) rows are that layout already, and oneDNN
    // takes it without reordering.
    auto grid2d = vis.fast ? x.view({b, size_y_, size_x_, d}).permute({0, 3, 1, 2})
                           : x.transpose(1, 2).reshape({b, d, size_y_, size_x_});
    x = refine->forward(grid2d).flatten(2).transpose(1, 2);
  }
  return ffn(x);
}

torch::Tensor BevLayerImpl::lift(const torch::Tensor& value, const torch::Tensor& w,
                                 const BevVisibility& vis) const {
  if (vis.fast) return liftToQueries(value, vis.dense_grid, w);
  // Sample each camera at its visible pillar points and add them, weighted, into their cells.
  const int64_t b = w.size(0), n = w.size(1), d = value.size(3);
  const auto v = value.permute({0, 3, 1, 2}).contiguous();  // (B*C, d, Hf, Wf)
  std::vector<torch::Tensor> rows;
  for (int64_t i = 0; i < b; ++i) {
    std::vector<torch::Tensor> cells, contrib;
    for (int64_t c = 0; c < cams_; ++c) {
      const size_t k = size_t(i * cams_ + c);
      if (vis.cell[k].numel() == 0) continue;
      auto s = torch::grid_sampler(v.narrow(0, int64_t(k), 1), vis.grid[k], 0, 0, false)
                   .view({d, -1})
                   .t();  // (K, d)
      auto wk = w[i].select(1, c).reshape({n * heights_}).index_select(0, vis.point[k]);
      cells.push_back(vis.cell[k]);
      contrib.push_back(s * wk.unsqueeze(1));
    }
    auto row = torch::zeros({n, d}, value.options());
    if (!cells.empty()) row = row.index_add(0, torch::cat(cells), torch::cat(contrib));
    rows.push_back(row);
  }
  return torch::stack(rows);
}

BevEncoderImpl::BevEncoderImpl(const InvDriverConfig& config) : config_(config) {
  const int64_t d = config.embed_dim, n = int64_t(config.bev_size_x) * config.bev_size_y;
  queries = register_parameter("queries", torch::randn({n, d}) * 0.02);
  cam_embed = register_parameter("cam_embed", torch::randn({config.num_cameras, d}) * 0.02);
  pos_enc = register_module("pos_enc", PositionEncoder(d));
  auto centres = cellCentres();  // (N, 2)
  const int64_t z = int64_t(config.pillar_heights.size());
  auto heights = torch::tensor(config.pillar_heights, torch::kFloat);
  auto pts = torch::ones({n, z, 4});
  pts.select(2, 0).copy_(centres.select(1, 0).unsqueeze(1).expand({n, z}));
  pts.select(2, 1).copy_(centres.select(1, 1).unsqueeze(1).expand({n, z}));
  pts.select(2, 2).copy_(heights.unsqueeze(0).expand({n, z}));
  pillars = register_buffer("pillars", pts.view({n * z, 4}));
  cells01 = register_buffer("cells01", BevRange::of(config).normalize(centres));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < config.bev_layers; ++i) layers->push_back(BevLayer(config));
}

torch::Tensor BevEncoderImpl::cellCentres() const {
  const auto& c = config_;
  const double dx = (c.range_x_max - c.range_x_min) / c.bev_size_x;
  const double dy = (c.range_y_max - c.range_y_min) / c.bev_size_y;
  auto xs = torch::arange(c.bev_size_x, torch::kFloat) * dx + (c.range_x_min + 0.5 * dx);
  auto ys = torch::arange(c.bev_size_y, torch::kFloat) * dy + (c.range_y_min + 0.5 * dy);
  auto mesh = torch::meshgrid({ys, xs}, "ij");  // (Hb, Wb) each
  return torch::stack({mesh[1].flatten(), mesh[0].flatten()}, -1);
}

BevEncoderImpl::PillarProjection BevEncoderImpl::projectPillars(
    const torch::Tensor& intrinsics, const torch::Tensor& extrinsics) const {
  auto cam = torch::matmul(extrinsics, pillars.t());          // (B, C, 4, N*Z)
  auto uvw = torch::matmul(intrinsics, cam.narrow(2, 0, 3));  // (B, C, 3, N*Z)
  PillarProjection p;
  p.depth = uvw.select(2, 2);
  auto safe = p.depth.clamp_min(1e-3);
  p.u = uvw.select(2, 0) / safe;
  p.v = uvw.select(2, 1) / safe;
  const double w = config_.image_width, h = config_.image_height;
  p.valid = (p.depth > 0.1)
                .logical_and(p.u >= 0)
                .logical_and(p.u <= w)
                .logical_and(p.v >= 0)
                .logical_and(p.v <= h);
  return p;
}

namespace {
// The size of a feature map of `stride` (3x3 stride-2 convolutions with padding 1).
int64_t featureSize(int64_t pixels, int64_t stride) {
  for (int64_t s = 1; s < stride; s *= 2) pixels = (pixels + 1) / 2;
  return pixels;
}
}  // namespace

std::pair<torch::Tensor, torch::Tensor> BevEncoderImpl::project(
    const torch::Tensor& intrinsics, const torch::Tensor& extrinsics) const {
  const int64_t b = intrinsics.size(0), cams = intrinsics.size(1);
  const int64_t n = int64_t(config_.bev_size_x) * config_.bev_size_y;
  const int64_t z = int64_t(config_.pillar_heights.size());
  const PillarProjection p = projectPillars(intrinsics, extrinsics);
  torch::Tensor grid;
  if (config_.lift_registration == "centres") {
    const int64_t stride = int64_t(1) << config_.backbone_channels.size();
    grid = featureCentreGrid(p.u, p.v, stride, featureSize(config_.image_width, stride),
                             featureSize(config_.image_height, stride));
  } else {  // grid_sample's [-1, 1] spans the feature map's outer edges (align_corners false)
    grid =
        torch::stack({p.u / config_.image_width * 2 - 1, p.v / config_.image_height * 2 - 1}, -1);
  }
  grid = grid.masked_fill(p.valid.logical_not().unsqueeze(-1), -2.0).view({b * cams, n, z, 2});
  return {grid, p.valid.view({b, cams, n, z})};
}

torch::Tensor BevEncoderImpl::depthFactors(const torch::Tensor& depth_probs,
                                           const torch::Tensor& intrinsics,
                                           const torch::Tensor& extrinsics) const {
  const int64_t b = intrinsics.size(0), cams = intrinsics.size(1);
  const int64_t n = int64_t(config_.bev_size_x) * config_.bev_size_y;
  const int64_t z = int64_t(config_.pillar_heights.size());
  TORCH_CHECK(depth_probs.dim() == 4 && depth_probs.size(0) == b * cams &&
                  depth_probs.size(1) == config_.depth_bins,
              "BevEncoder: depth_probs must be (B*C, ", config_.depth_bins, ", H8, W8)");
  const PillarProjection p = projectPillars(intrinsics, extrinsics);
  auto grid8 = featureCentreGrid(p.u, p.v, 8, depth_probs.size(3), depth_probs.size(2))
                   .masked_fill(p.valid.logical_not().unsqueeze(-1), -2.0)
                   .flatten(0, 1);  // (B*C, N*Z, 2)
  auto f = depthFactor(depth_probs, grid8, p.depth.flatten(0, 1), config_);
  return f.view({b, cams, n, z}).permute({0, 2, 1, 3});
}

BevVisibility BevEncoderImpl::visibility(const torch::Tensor& intrinsics,
                                         const torch::Tensor& extrinsics, bool fast) const {
  auto [grid, valid] = project(intrinsics, extrinsics);
  const int64_t bc = grid.size(0), z = int64_t(config_.pillar_heights.size());
  BevVisibility vis;
  vis.valid = valid.permute({0, 2, 1, 3});  // (B, N, C, Z)
  vis.dense_grid = grid;
  vis.fast = fast;
  if (fast) return vis;
  auto flat_valid = valid.flatten(0, 1).flatten(1);  // (B*C, N*Z)
  auto flat_grid = grid.view({bc, -1, 2});
  for (int64_t k = 0; k < bc; ++k) {
    auto idx = flat_valid[k].nonzero().squeeze(1);
    vis.point.push_back(idx);
    vis.cell.push_back(idx.floor_divide(z));
    vis.grid.push_back(flat_grid[k].index_select(0, idx).view({1, 1, -1, 2}));
  }
  return vis;
}

const torch::Tensor& BevEncoderImpl::cellEncoding() {
  std::vector<torch::Tensor> inputs = pos_enc->parameters();
  inputs.push_back(cells01);
  auto stamp = versionStamp(inputs);
  if (stamp != cache_.pos_stamp || !cache_.pos.defined()) {
    cache_.pos = pos_enc(cells01).unsqueeze(0);
    cache_.pos_stamp = std::move(stamp);
  }
  return cache_.pos;
}

const BevVisibility& BevEncoderImpl::fastVisibility(const torch::Tensor& intrinsics,
                                                    const torch::Tensor& extrinsics) {
  auto stamp = versionStamp({pillars});
  if (!cache_.intrinsics.defined() || stamp != cache_.pillar_stamp ||
      !torch::equal(cache_.intrinsics, intrinsics) ||
      !torch::equal(cache_.extrinsics, extrinsics)) {
    cache_.vis = visibility(intrinsics, extrinsics, /*fast=*/true);
    cache_.pillar_stamp = std::move(stamp);
    cache_.intrinsics = intrinsics.clone();
    cache_.extrinsics = extrinsics.clone();
  }
  return cache_.vis;
}

torch::Tensor BevEncoderImpl::forward(const torch::Tensor& features,
                                      const torch::Tensor& intrinsics,
                                      const torch::Tensor& extrinsics,
                                      const torch::Tensor& depth_probs) {
  TORCH_CHECK(features.dim() == 5 && features.size(1) == config_.num_cameras,
              "BevEncoder: features must be (B, ", config_.num_cameras, ", d, Hf, Wf)");
  const int64_t b = features.size(0), cams = features.size(1), d = features.size(2);
  const auto intr = intrinsics.to(features.scalar_type());
  const auto extr = extrinsics.to(features.scalar_type());
  const bool fast = fastInference(features), cached = fast && !is_training();
  const BevVisibility vis = cached ? fastVisibility(intr, extr) : visibility(intr, extr, fast);
  const auto pos = cached ? cellEncoding() : pos_enc(cells01).unsqueeze(0);
  auto value = (features + cam_embed.view({1, cams, d, 1, 1})).flatten(0, 1);
  const auto factor = depth_probs.defined()
                          ? depthFactors(depth_probs.to(features.scalar_type()), intr, extr)
                          : torch::Tensor();
  auto x = queries.unsqueeze(0).expand({b, -1, -1});
  for (const auto& layer : *layers) x = layer->as<BevLayer>()->forward(x, pos, value, vis, factor);
  const int64_t hb = config_.bev_size_y, wb = config_.bev_size_x;
  // The fast path hands its rows on as they are, a channels-last (B, d, Hb, Wb) view.
  return vis.fast ? x.view({b, hb, wb, d}).permute({0, 3, 1, 2})
                  : x.transpose(1, 2).reshape({b, d, hb, wb});
}

}  // namespace invd
