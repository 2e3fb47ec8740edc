// InVDriver's training losses (VAD's terms, weights and thresholds; MODEL.md "Losses"): map and
// agent set losses with Hungarian matching, motion, planning L1 and the vectorized planning
// constraints (ego-agent collision, ego-boundary overstepping, ego-lane direction).
#pragma once

#include <torch/torch.h>

#include <map>
#include <string>
#include <vector>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/plan_constraints.h"

namespace invd {

// Ground truth of one sample, ego frame at the sample's time (x forward, y left, metres).
struct SampleTargets {
  torch::Tensor map_labels;          // (Nm) int64, MapClass order
  torch::Tensor map_points;          // (Nm, M_P, 2) float; polygons go round, first not repeated
  torch::Tensor map_closed;          // (Nm) bool: polygon
  torch::Tensor agent_labels;        // (Na) int64, AgentClass order
  torch::Tensor agent_boxes;         // (Na, 5) float: x, y, length, width, yaw
  torch::Tensor agent_velocity;      // (Na, 2) float, m/s
  torch::Tensor agent_future;        // (Na, N_P, 2) future centres minus the current centre
  torch::Tensor agent_future_valid;  // (Na, N_P) bool
  torch::Tensor ego_future;          // (K_P, 2) future rear-axle positions
  torch::Tensor ego_future_valid;    // (K_P) bool
  int64_t command = 2;               // Command order: 0 right, 1 left, 2 straight
  torch::Tensor depth;               // (C, H8, W8) float metres, 0 sky; with loss.depth only
  // With bev_heads: the sample's BevRaster (planner/bev_raster.h) on the model's BEV grid.
  torch::Tensor bev_rasters;  // (kBevRasterChannels, Hb, Wb) float 0/1
  torch::Tensor bev_known;    // (kBevRasterChannels) bool: the raster's target is known
  torch::Tensor bev_heatmap;  // (1, Hb, Wb) float
  torch::Tensor bev_boxes;    // (kBevBoxCode, Hb, Wb) float, set at the peaks
  torch::Tensor bev_peaks;    // (Hb, Wb) bool
};

// Named, weighted loss terms; "total" is their sum. Keys: map_cls, map_pts, map_dir, det_cls,
// det_box, motion_reg, motion_cls, plan_l1, with planning constraints plan_collision,
// plan_boundary, plan_direction, and with loss.aux_layers (and more than one decoder layer)
// aux_map (map_cls + map_pts + map_dir over the earlier map layers) and aux_det (det_cls +
// det_box over the earlier detection layers), and trunkLosses' terms. With trunk_only only
// trunkLosses. All are scalars.
using LossTerms = std::map<std::string, torch::Tensor>;

// The ego-MLP baseline's loss: {"plan_l1": mean |error| over valid future coordinates, "total":
// the same}; plan (B, steps, 2).
LossTerms egoMlpLoss(const torch::Tensor& plan, const std::vector<SampleTargets>& targets);

// plan_losses = false (VAD stage 1) drops the constraints; train.cpp also drops plan_l1 from total.
LossTerms computeLosses(const ModelOutput& out, const std::vector<SampleTargets>& targets,
                        const InvDriverConfig& config, bool plan_losses = true);

// The shared trunk's weighted terms ("depth", "bev_raster", "bev_centre", "bev_box" where their
// weights are on) and their "total"; computeLosses with trunk_only is this alone.
LossTerms trunkLosses(const ModelOutput& out, const std::vector<SampleTargets>& targets,
                      const InvDriverConfig& config);

// The dense BEV heads' terms (each unweighted): "bev_raster" (binary cross-entropy per known
// raster, its positives weighted by the batch's negatives per positive, at most 20),
// "bev_centre" (CenterNet's penalty-reduced focal loss over the positives), "bev_box" (L1 of
// the box code at the centres).
LossTerms bevLosses(const BevHeadsOutput& dense, const std::vector<SampleTargets>& targets);

// The depth head's mean cross-entropy over every camera's stride-8 cells (out.depth_logits)
// against the bins (depthBin) of the targets' depth; unweighted.
torch::Tensor depthLoss(const ModelOutput& out, const std::vector<SampleTargets>& targets,
                        const InvDriverConfig& config);

LossTerms mapLosses(const torch::Tensor& points01, const torch::Tensor& logits,
                    const std::vector<SampleTargets>& targets, const InvDriverConfig& config);
LossTerms agentLosses(const torch::Tensor& logits, const torch::Tensor& boxes,
                      const torch::Tensor& motion, const torch::Tensor& motion_logits,
                      const std::vector<SampleTargets>& targets, const InvDriverConfig& config);

// perception: ground_truth: agent slot k is the target's agent k (no matching); motion_reg and
// motion_cls only (computeLosses adds the planning terms and no map or detection term).
LossTerms groundTruthMotionLosses(const torch::Tensor& motion, const torch::Tensor& motion_logits,
                                  const std::vector<SampleTargets>& targets,
                                  const InvDriverConfig& config);

// --- pieces, exposed for tests -----------------------------------------------------------------

// Sum of the sigmoid focal loss (mmdet's form) over all elements; targets in {0, 1}.
torch::Tensor sigmoidFocalLoss(const torch::Tensor& logits, const torch::Tensor& targets,
                               double alpha, double gamma);

// Every equivalent ordering of each target element: polylines both directions, polygons every
// start point in both directions. (N, 2 * M_P, M_P, 2); polylines repeat their two orderings.
torch::Tensor equivalentOrderings(const torch::Tensor& points, const torch::Tensor& closed);

// Box code of targets (Na, 8): x, y, log length, log width, sin yaw, cos yaw, vx, vy.
torch::Tensor encodeBoxes(const torch::Tensor& boxes, const torch::Tensor& velocity);

}  // namespace invd
