// Time to collision: ego and agents projected at constant velocity on a fixed time grid
// (METRICS.md min_ttc: 0.1 s step, 3 s horizon).
#pragma once

#include "sim/world/types.h"

namespace invd {

// Ego speed below which there is no time to collision (infinity), m/s.
constexpr double kTtcStoppedSpeed = 0.1;

// The first grid time t = k * step (k >= 1, t <= horizon) at which the ego box, moved along
// its heading at its speed, overlaps an agent box moved with agentVelocity(); infinity if none.
// Skipped: agents already overlapping at t = 0 (a collision, not a TTC) and agents behind the
// ego (isBehind from the rear axle: nuPlan ignores being hit from the rear). Infinity when the
// ego speed is below kTtcStoppedSpeed. Broad phase per agent: the interval in which the two
// bounding circles meet is solved in closed form (relative motion is linear), and only grid
// times inside it get the FCL test; agents whose circles never meet within the horizon (centre
// distance > (ego speed + agent speed) * horizon + half diagonals, and more) cost nothing more.
double timeToCollision(const Scene& scene, double horizon = 3.0, double step = 0.1);

}  // namespace invd
