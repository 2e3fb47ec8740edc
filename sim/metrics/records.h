// What the closed loop records each tick, and what a scenario run adds at its end; the input
// of every closed-loop figure in METRICS.md.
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

struct RunRecord {
  std::vector<TickRecord> ticks;
  double dt = 0.1;
  double duration = 0;          // scenario duration limit, s
  double route_length = 0;      // m
  double expert_progress = -1;  // m reached by sumo-expert on this scenario and seed; < 0 unknown
  bool route_completed = false;
  // route_end, duration, collision, route_deviation, blocked or error (METRICS.md ended_by).
  std::string ended_by = "duration";
  std::vector<EventOutcome> events;  // every scripted event: applied or skipped, and why
  std::vector<double> planner_ms;    // wall time of each planning call
  // Planning calls whose plan was invalid or that threw (the ego then brakes along its lane).
  int planner_faults = 0;
  std::string first_fault;  // why the first faulty call was refused
};

}  // namespace invd
