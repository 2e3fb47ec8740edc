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
};

// Named, weighted loss terms; "total" is their sum. Keys: map_cls, map_pts, map_dir, det_cls,
// det_box, motion_reg, motion_cls, plan_l1, with planning constraints plan_collision,
// plan_boundary, plan_direction, and with loss.aux_layers (and more than one decoder layer)
// aux_map (map_cls + map_pts + map_dir over the earlier map layers) and aux_det (det_cls +
// det_box over the earlier detection layers). All are scalars.
using LossTerms = std::map<std::string, torch::Tensor>;

// The ego-MLP baseline's loss: {"plan_l1": mean |error| over valid future coordinates, "total":
// the same}; plan (B, steps, 2).
LossTerms egoMlpLoss(const torch::Tensor& plan, const std::vector<SampleTargets>& targets);

// plan_losses = false (VAD stage 1) drops the constraints; train.cpp also drops plan_l1 from total.
LossTerms computeLosses(const ModelOutput& out, const std::vector<SampleTargets>& targets,
                        const InvDriverConfig& config, bool plan_losses = true);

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
