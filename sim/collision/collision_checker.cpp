#include "sim/collision/collision_checker.h"

namespace invd {

CollisionEvent classifyCollision(const Scene& scene, const Agent& agent, int ego_lane) {
  CollisionEvent e;
  e.time = scene.time;
  e.agent_id = agent.id;
  e.agent_class = agent.cls;
  if (scene.ego.speed <= kStoppedSpeed) {
    e.kind = "stopped_ego";
    e.at_fault = false;
  } else if (agentVelocity(agent).norm() <= kStoppedSpeed) {
    e.kind = "stopped_track";
    e.at_fault = true;
  } else if (isBehind(scene.ego.pose, agent.box.centre())) {
    e.kind = "active_rear";
    e.at_fault = false;
  } else {
    const std::vector<Vec2> c = scene.ego_box.corners();  // front-left, ..., front-right
    if (segmentIntersectsBox(c[0], c[3], agent.box)) {
      e.kind = "active_front";
      e.at_fault = true;
    } else {
      e.kind = "active_lateral";
      e.at_fault = ego_lane < 0;
    }
  }
  return e;
}

std::vector<const Agent*> collidingAgents(const Scene& scene) {
  std::vector<const Agent*> out;
  for (const Agent& a : scene.agents)
    if (boxesOverlap(scene.ego_box, a.box)) out.push_back(&a);
  return out;
}

std::vector<CollisionEvent> CollisionMonitor::update(const Scene& scene, int ego_lane) {
  std::vector<CollisionEvent> events;
  for (const Agent& a : scene.agents) {
    if (!boxesOverlap(scene.ego_box, a.box)) continue;
    if (!collided_.insert(a.id).second) continue;
    events.push_back(classifyCollision(scene, a, ego_lane));
  }
  return events;
}

}  // namespace invd
