// InVDriver's BEV encoder: learned BEV queries on the grid, spatial cross-attention that lifts a
// pillar of reference heights per cell and samples every camera through the rig, then
// convolutional refinement (no dense attention over the grid) and an FFN, per layer.
#pragma once

#include <torch/torch.h>

#include <utility>
#include <vector>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

// The pillar points that land inside each camera (typically ~1/5 of all): sampling only these
// is ~5x cheaper than sampling every (cell, height, camera) and masking.
struct BevVisibility {
  // The fast inference path (BevEncoder::setFastKernels): the lists stay empty, the layers lift
  // with liftToQueries (fast_sampling.h), which reads the dense grid and skips points of weight 0,
  // and refine the grid channels last.
  bool fast = false;
  torch::Tensor valid;               // (B, N, C, Z) bool
  torch::Tensor dense_grid;          // (B*C, N, Z, 2): every point, -2 (outside) where not valid
  std::vector<torch::Tensor> grid;   // per (b, c): (1, 1, K, 2) grid_sample coordinates
  std::vector<torch::Tensor> point;  // per (b, c): (K) flat (cell * Z + height) indices
  std::vector<torch::Tensor> cell;   // per (b, c): (K) cell indices
};

// One BEV encoder layer: spatial cross-attention -> residual conv blocks -> FFN.
class BevLayerImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  BevLayerImpl(const InvDriverConfig& config);
  // q (B, N, d), pos (1, N, d), value (B*C, d, Hf, Wf); depth_factor (B, N, C, Z) scales each
  // point's weight where defined (BevEncoderImpl::depthFactors).
  torch::Tensor forward(const torch::Tensor& q, const torch::Tensor& pos,
                        const torch::Tensor& value, const BevVisibility& vis,
                        const torch::Tensor& depth_factor = {});
  torch::nn::Linear weights{nullptr}, value_proj{nullptr}, out_proj{nullptr};
  torch::nn::LayerNorm norm{nullptr};
  torch::nn::Sequential refine{nullptr};
  Ffn ffn{nullptr};

 private:
  // The cameras sampled into the cells, weighted by w (B, N, C, Z).
  torch::Tensor lift(const torch::Tensor& value, const torch::Tensor& w,
                     const BevVisibility& vis) const;
  int64_t cams_, heights_, size_x_, size_y_;
};
TORCH_MODULE(BevLayer);

class BevEncoderImpl : public torch::nn::Module, public FastKernelSwitch {
 public:
  explicit BevEncoderImpl(const InvDriverConfig& config);
  // features (B, C, d, Hf, Wf), intrinsics (B, C, 3, 3) in pixels of the model input image,
  // extrinsics (B, C, 4, 4) ego -> camera (x right, y down, z forward) -> BEV (B, d, Hb, Wb).
  // With depth_probs (B*C, D, H8, W8) (the depth head's softmax; config.depth_lift) each pillar
  // point is weighted by depthFactors.
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& intrinsics,
                        const torch::Tensor& extrinsics, const torch::Tensor& depth_probs = {});
  // Every pillar point in every camera: pixel coordinates u, v, depth along the camera axis
  // and validity (in front of the camera, depth > 0.1 m, and inside the image), (B, C, N*Z) each.
  struct PillarProjection {
    torch::Tensor u, v, depth, valid;
  };
  PillarProjection projectPillars(const torch::Tensor& intrinsics,
                                  const torch::Tensor& extrinsics) const;
  // Every cell's pillar points in every camera: grid_sample coordinates (B*C, N, Z, 2) and
  // validity (B, C, N, Z): in front of the camera (depth > 0.1 m) and inside the image.
  std::pair<torch::Tensor, torch::Tensor> project(const torch::Tensor& intrinsics,
                                                  const torch::Tensor& extrinsics) const;
  // depth_factor (depth_head.h) of every pillar point under depth_probs (B*C, D, H8, W8),
  // (B, N, C, Z); 0 where a point is not valid.
  torch::Tensor depthFactors(const torch::Tensor& depth_probs, const torch::Tensor& intrinsics,
                             const torch::Tensor& extrinsics) const;
  // With fast = true only valid and dense_grid are filled (the fused lifting reads no more).
  BevVisibility visibility(const torch::Tensor& intrinsics, const torch::Tensor& extrinsics,
                           bool fast = false) const;
  // With the switch on (the default; FastKernelSwitch), inference with autograd off takes the
  // fast path of BevVisibility.
  // Cell centres, (N, 2) metres, row-major over (y, x).
  torch::Tensor cellCentres() const;

  torch::Tensor queries, cam_embed, pillars, cells01;
  PositionEncoder pos_enc{nullptr};
  torch::nn::ModuleList layers{nullptr};

 private:
  // On the fast path outside training, the cells' position encoding and the rig's visibility are
  // computed again only when their inputs change: the encoder's parameters and buffers, or the
  // intrinsics and extrinsics (compared by value; for a fixed rig they never do).
  struct ConstantCache {
    std::vector<int64_t> pos_stamp, pillar_stamp;
    torch::Tensor pos, intrinsics, extrinsics;
    BevVisibility vis;
  };
  const torch::Tensor& cellEncoding();
  const BevVisibility& fastVisibility(const torch::Tensor& intrinsics,
                                      const torch::Tensor& extrinsics);
  InvDriverConfig config_;
  ConstantCache cache_;
};
TORCH_MODULE(BevEncoder);

}  // namespace invd
