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

// Planning constraints, per step (no reduction; the losses take the mean). ego (B, T, 2) planned
// positions. Collision: agents (B, A, T, 2) future positions, valid (B, A); returns (B, T, 2):
// [lateral max(0, lat - min|dy|), longitudinal max(0, lon - min|dx|)] over agents within
// `radius` at step t.
torch::Tensor planCollisionCost(const torch::Tensor& ego, const torch::Tensor& agents,
                                const torch::Tensor& valid, const LossConfig& l);
// Clearance (LossConfig::plan_clearance): centre (B, T, 2) ego box centres, heading (B, T, 2)
// unit vectors, agents (B, A, T, 2) future centres, shapes (B, A, 3) length, width, yaw, valid
// (B, A) or (B, A, T) -> (B, T): over the agents ahead of the ego centre, the largest
// min(overlap along the ego's heading, overlap across it) of the ego box grown by the clearance
// margins and the agent box, 0 where none overlaps.
torch::Tensor planClearanceCost(const torch::Tensor& centre, const torch::Tensor& heading,
                                const torch::Tensor& agents, const torch::Tensor& shapes,
                                const torch::Tensor& valid, const LossConfig& l);
// Boundary: elements (B, V, P, 2) metres, valid (B, V) -> (B, T): max(0, thr - d), zero from
// the step whose segment crosses the nearest boundary.
torch::Tensor planBoundaryCost(const torch::Tensor& ego, const torch::Tensor& boundaries,
                               const torch::Tensor& valid, const LossConfig& l);
// Direction: dividers (B, V, P, 2), valid (B, V) -> (B, T): |yaw difference| folded to
// [-pi/2, pi/2], zero where the nearest divider point is farther than the threshold or where the
// ego moves less than the minimum between its first and last point.
torch::Tensor planDirectionCost(const torch::Tensor& ego, const torch::Tensor& dividers,
                                const torch::Tensor& valid, const LossConfig& l);

}  // namespace invd
