// Ego-agent collisions per tick (FCL oriented boxes) and nuPlan's at-fault classification;
// CollisionMonitor reports each agent's first collision of a scenario once.
#pragma once

#include <functional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "sim/collision/box_overlap.h"
#include "sim/world/tick_record.h"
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

// The poses of the ego and an agent at fraction u in [0, 1] of the way from one tick to the
// next: centres and headings interpolated linearly (headings the short way round).
Box2 interpolateBox(const Box2& a, const Box2& b, double u);

// Sub-steps that sweep two box motions finely enough that no overlap is missed: the relative
// centre moves at most a quarter of the smallest box side per sub-step (and the turn moves no
// corner further), at least 1, at most 400.
int sweepSubsteps(const Box2& ego0, const Box2& ego1, const Box2& agent0, const Box2& agent1);

class CollisionMonitor {
 public:
  // New collision events of this tick: agents that touched the ego at any moment since the last
  // update (both motions swept with sweepSubsteps; agents new this tick are tested where they
  // are) and never collided with it before in this scenario. The event is classified at the
  // first touching sub-step. ego_lane_of(box): DrivableAreaIndex::laneContainingBox of the ego
  // box, -1 when the ego is not fully inside one lane (asked only when there is a contact).
  std::vector<CollisionEvent> update(const Scene& scene,
                                     const std::function<int(const Box2&)>& ego_lane_of);
  // The same with a fixed answer for the ego lane (hand-made scenes).
  std::vector<CollisionEvent> update(const Scene& scene, int ego_lane) {
    return update(scene, [ego_lane](const Box2&) { return ego_lane; });
  }

  size_t collidedAgents() const { return collided_.size(); }
  void reset();

 private:
  std::unordered_set<std::string> collided_;
  bool have_last_ = false;
  double last_time_ = 0;
  EgoState last_ego_;
  Box2 last_ego_box_;
  std::unordered_map<std::string, Box2> last_agents_;
};

}  // namespace invd
