// What the closed loop records each tick: collision and the infraction checks fill it, the
// metrics read it (METRICS.md). A world value, so that neither includes the other.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sim/world/types.h"

namespace invd {

struct CollisionEvent {
  double time = 0;
  std::string agent_id;
  AgentClass agent_class = AgentClass::car;
  bool at_fault = true;
  std::string
      kind;  // nuPlan's type: stopped_ego, stopped_track, active_front, active_rear, active_lateral
};

// One tick of the closed loop, after the infraction checks.
struct TickRecord {
  double time = 0;
  Pose2 ego_pose;  // rear axle
  double speed = 0;
  double route_progress = 0;  // m along the route path
  double speed_limit = 13.9;
  bool off_road = false;    // some corner more than 0.3 m outside the drivable area
  bool in_corridor = true;  // box centre on a lane of the route's corridor, in its direction
  bool wrong_way = false;   // box centre on lanes that all run against the ego heading (> 90 deg)
  bool red_light_crossed = false;
  double ttc = std::numeric_limits<double>::infinity();  // s, constant-velocity projection
  std::vector<CollisionEvent> new_collisions;            // events that began this tick
};

}  // namespace invd
