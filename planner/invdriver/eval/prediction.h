// One planner's output on one dataset sample in world types (the plan, and for InVDriver its
// perception and prediction), as open-loop evaluation reads it and inference converts it to a Plan.
#pragma once

#include <vector>

#include "sim/world/types.h"

namespace invd {

// Ego frame at the sample's time (x forward, y left, origin at the rear axle).
struct OpenLoopPrediction {
  std::vector<Vec2> plan;  // planned rear-axle positions at 0.5, 1.0, ... 3.0 s
  // Perception and prediction; only read when `perception` is set (else their figures are
  // null): map elements with scores, agents with scores and, per agent, N_I future modes
  // (absolute ego-frame positions at the same steps as the plan) in the model's order with their
  // probabilities (softmax of the mode logits).
  bool perception = false;
  std::vector<MapElement> map;
  std::vector<double> map_scores;
  std::vector<Agent> agents;
  std::vector<double> agent_scores;
  std::vector<std::vector<Polyline>> futures;
  std::vector<std::vector<double>> future_scores;
  // Every planned mode, the chosen one (plan == plan_modes[chosen]) and, where known, each
  // mode's score (planModeScores in decode.h; empty for planners without one).
  std::vector<std::vector<Vec2>> plan_modes;
  std::vector<double> plan_scores;
  int chosen = 0;
};

}  // namespace invd
