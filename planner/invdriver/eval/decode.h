// InVDriver's outputs in world types: the one decoding that open-loop evaluation and inference
// (InvDriverPlanner) share, and the score of each planned mode.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "planner/invdriver/eval/prediction.h"
#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/model.h"
#include "sim/world/plan.h"

namespace invd {

// One prediction per sample, ego frame: every map element (points in metres, score: max sigmoid
// over classes, class: its argmax), every agent (the same for scores and classes; box sizes from
// their logs, yaw from sin/cos) with its N_I futures (absolute positions) and their
// probabilities, every planned mode with planModeScores, and the plan: the command's mode
// (planMode). command (B) int64 as in ModelInput.
std::vector<OpenLoopPrediction> decodePredictions(const ModelOutput& out,
                                                  const torch::Tensor& command,
                                                  const InvDriverConfig& cfg);

// Each planned mode's score under the model's own predictions: 1 - the largest risk of a
// predicted agent, where an agent's risk is its score times the total probability of its
// future modes along which its box overlaps the ego box on the plan at the same step (agent
// heading from its motion). 1: no predicted agent is in the way; 0: a certain agent is.
std::vector<double> planModeScores(const OpenLoopPrediction& p, const EgoGeometry& ego = {});

// The Plan of a decoded prediction: every mode with its score, chosen, dt, and as debug output
// the map elements and agents whose score reaches the thresholds, each agent's futures most
// likely first. With stop_speed > 0, Plan::stop when the chosen mode's mean speed over its
// first second (its path length to t = 1 s) is below stop_speed.
Plan planFromPrediction(const OpenLoopPrediction& p, double dt, double map_score_threshold,
                        double agent_score_threshold, double stop_speed = 0);

// The mean speed over the first `seconds` of a plan of points at dt (the path from the origin).
double meanSpeedOver(const std::vector<Vec2>& points, double dt, double seconds);

}  // namespace invd
