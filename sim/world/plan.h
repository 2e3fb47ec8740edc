// What a planner returns and the renderer draws: planned modes in the ego frame at plan time
// (x forward, y left, origin at the rear axle), and what a learned planner perceived.
#pragma once

#include <vector>

#include "sim/world/types.h"

namespace invd {

// One planned mode: future rear-axle positions at dt, 2 dt, ... in the ego frame at plan time.
struct Trajectory {
  std::vector<Vec2> points;
  double score = 0;
};

// What a learned planner perceived, for drawing (ego frame).
struct PlanDebug {
  std::vector<MapElement> map;
  std::vector<Agent> agents;
  std::vector<std::vector<Polyline>> agent_futures;  // per agent, per mode
};

struct Plan {
  std::vector<Trajectory> modes;
  int chosen = 0;
  double dt = 0.5;
  // The planner commits to standing still: the tracker brakes to a stop and holds there,
  // whatever small motion the modes still contain.
  bool stop = false;
  PlanDebug debug;
  const Trajectory& best() const { return modes.at(size_t(chosen)); }
};

}  // namespace invd
