// Ego-agent collisions per tick (FCL oriented boxes) and nuPlan's at-fault classification;
// CollisionMonitor reports each agent's first collision of a scenario once.
#pragma once

#include <string>
#include <unordered_set>
#include <vector>

#include "sim/collision/box_overlap.h"
#include "sim/metrics/records.h"
#include "sim/world/types.h"

namespace invd {

// nuPlan's stopped threshold (STOPPED_SPEED_THRESHOLD), m/s, for the ego and for agents.
constexpr double kStoppedSpeed = 0.05;

// Classifies an ego-agent collision as nuPlan's get_collision_type does, in this order:
//   stopped_ego     ego speed <= 0.05 m/s                                   not at fault
//   stopped_track   agent speed <= 0.05 m/s                                 at fault
//   active_rear     agent centre behind the ego: the direction rear axle -> agent centre is
//                   more than 150 deg from the ego heading (nuPlan's is_agent_behind)
//                                                                           not at fault
//   active_front    the ego's front edge (front-left to front-right corner) meets the agent
//                   box: the ego drove into it                              at fault
//   active_lateral  anything else (side contact); at fault when the ego is not fully inside
//                   one lane (ego_lane < 0: straddling lanes, in a junction or off road),
//                   not at fault when it is
// Agent speed is the norm of agentVelocity(). Only kind and at_fault are filled in.
CollisionEvent classifyCollision(const Scene& scene, const Agent& agent, int ego_lane);

// Agents whose boxes overlap the ego box in this scene (broad phase, then FCL).
std::vector<const Agent*> collidingAgents(const Scene& scene);

class CollisionMonitor {
 public:
  // New collision events of this tick: agents overlapping the ego now that never collided
  // with it before in this scenario. ego_lane: DrivableAreaIndex::laneContainingBox of the ego
  // box, -1 when the ego is not fully inside one lane.
  std::vector<CollisionEvent> update(const Scene& scene, int ego_lane);

  size_t collidedAgents() const { return collided_.size(); }
  void reset() { collided_.clear(); }

 private:
  std::unordered_set<std::string> collided_;
};

}  // namespace invd
