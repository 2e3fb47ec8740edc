// Per-tick infraction checks of one scenario (collisions, off road, red light, TTC): what the
// closed loop calls after each step to fill its TickRecord.
#pragma once

#include "sim/collision/collision_checker.h"
#include "sim/collision/drivable_area.h"
#include "sim/collision/red_light.h"
#include "sim/collision/ttc.h"
#include "sim/metrics/records.h"

namespace invd {

// METRICS.md: a corner more than this outside the drivable area is off road, m.
constexpr double kOffRoadTolerance = 0.3;
// Slack for "fully inside one lane" in the at-fault rule, m.
constexpr double kInLaneTolerance = 0.1;

class InfractionChecker {
 public:
  explicit InfractionChecker(const DrivableArea& area);

  // Fills rec.off_road, rec.red_light_crossed, rec.ttc and rec.new_collisions for the scene
  // after a step. front_s_before/after: arc length of the ego front along the route path
  // before and after the step (for stop lines).
  void check(const Scene& scene, double front_s_before, double front_s_after, TickRecord& rec);

  const DrivableAreaIndex& drivableArea() const { return area_; }
  const CollisionMonitor& collisions() const { return collisions_; }
  const RedLightMonitor& redLights() const { return red_lights_; }

 private:
  DrivableAreaIndex area_;
  CollisionMonitor collisions_;
  RedLightMonitor red_lights_;
};

}  // namespace invd
