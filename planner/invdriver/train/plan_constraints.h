// The vectorized planning constraints of InVDriver's losses (VAD's ego-agent collision,
// ego-boundary overstepping and ego-lane direction, plus the box clearance): per-step costs of a
// planned trajectory against agents and map elements, differentiable in the plan.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/model/config.h"

namespace invd {

// Where filtered-out agents and map points are moved, so that no constraint sees them (VAD).
constexpr double kFarAway = 1e6;

// Positions before each step of ego (B, T, 2): the origin, then the plan's points.
torch::Tensor stepStarts(const torch::Tensor& ego);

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
