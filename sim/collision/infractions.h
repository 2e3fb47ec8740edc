// Per-tick infraction checks of one scenario (collisions swept between ticks, off road, wrong
// way, the route corridor, red light, TTC): what the closed loop calls after each step to fill
// its TickRecord.
#pragma once

#include <vector>

#include "sim/collision/collision_checker.h"
#include "sim/collision/drivable_area.h"
#include "sim/collision/red_light.h"
#include "sim/collision/ttc.h"
#include "sim/world/tick_record.h"

namespace invd {

// METRICS.md: a corner more than this outside the drivable area is off road, m.
constexpr double kOffRoadTolerance = 0.3;
// Slack for "fully inside one lane" in the at-fault rule, m.
constexpr double kInLaneTolerance = 0.1;

class InfractionChecker {
 public:
  // corridor: indices into area.lanes of the route's lanes and junction connections
  // (routeCorridor); empty: every position counts as in the corridor.
  explicit InfractionChecker(const DrivableArea& area, std::vector<int> corridor = {},
                             double corridor_tolerance = 1.0);

  // Fills every check of rec for the scene after a step. front_s_before/after: arc length of
  // the ego front along the route path before and after the step (for stop lines).
  void check(const Scene& scene, double front_s_before, double front_s_after, TickRecord& rec);

  // Heading more than 90 deg from the direction of every lane under the box centre, outside
  // junctions. False off every lane.
  bool wrongWay(const Pose2& centre) const;
  // The box centre within the tolerance of a corridor lane whose direction is within 90 deg.
  bool inCorridor(const Pose2& centre) const;

  const DrivableAreaIndex& drivableArea() const { return area_; }
  const CollisionMonitor& collisions() const { return collisions_; }
  const RedLightMonitor& redLights() const { return red_lights_; }

 private:
  DrivableAreaIndex area_;
  std::vector<int> corridor_;  // sorted
  double corridor_tolerance_;
  CollisionMonitor collisions_;
  RedLightMonitor red_lights_;
};

}  // namespace invd
