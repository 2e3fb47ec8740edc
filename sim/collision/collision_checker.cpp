#include "sim/collision/collision_checker.h"

#include <algorithm>
#include <cmath>

#include "sim/world/frames.h"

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

Box2 interpolateBox(const Box2& a, const Box2& b, double u) {
  Box2 out = b;
  out.x = a.x + u * (b.x - a.x);
  out.y = a.y + u * (b.y - a.y);
  out.yaw = a.yaw + u * wrapAngle(b.yaw - a.yaw);
  return out;
}

int sweepSubsteps(const Box2& e0, const Box2& e1, const Box2& a0, const Box2& a1) {
  const Vec2 rel = (a1.centre() - e1.centre()) - (a0.centre() - e0.centre());
  const double smallest = std::max(0.05, std::min({e1.length, e1.width, a1.length, a1.width}));
  const double turn = std::abs(wrapAngle(e1.yaw - e0.yaw)) * halfDiagonal(e1) +
                      std::abs(wrapAngle(a1.yaw - a0.yaw)) * halfDiagonal(a1);
  const double travel = rel.norm() + turn;
  return std::clamp(int(std::ceil(travel / (0.25 * smallest))), 1, 400);
}

void CollisionMonitor::reset() {
  collided_.clear();
  have_last_ = false;
  last_agents_.clear();
}

std::vector<CollisionEvent> CollisionMonitor::update(
    const Scene& scene, const std::function<int(const Box2&)>& ego_lane_of) {
  std::vector<CollisionEvent> events;
  for (const Agent& a : scene.agents) {
    if (collided_.count(a.id)) continue;
    const auto last = have_last_ ? last_agents_.find(a.id) : last_agents_.end();
    if (last == last_agents_.end()) {  // new this tick: where it is now
      if (!boxesOverlap(scene.ego_box, a.box)) continue;
      collided_.insert(a.id);
      events.push_back(classifyCollision(scene, a, ego_lane_of(scene.ego_box)));
      continue;
    }
    // Broad phase: the closest approach of the two centres over the tick, moving linearly.
    const Vec2 d0 = last->second.centre() - last_ego_box_.centre();
    const Vec2 d1 = a.box.centre() - scene.ego_box.centre();
    const Vec2 dd = d1 - d0;
    const double u_min =
        dd.squaredNorm() > 1e-12 ? std::clamp(-d0.dot(dd) / dd.squaredNorm(), 0.0, 1.0) : 1.0;
    if ((d0 + u_min * dd).norm() > halfDiagonal(scene.ego_box) + halfDiagonal(a.box)) continue;
    const int n = sweepSubsteps(last_ego_box_, scene.ego_box, last->second, a.box);
    for (int k = 1; k <= n; ++k) {
      const double u = double(k) / n;
      Scene at;  // what classifyCollision reads, at the sub-step
      at.time = last_time_ + u * (scene.time - last_time_);
      at.ego = scene.ego;
      at.ego.speed = last_ego_.speed + u * (scene.ego.speed - last_ego_.speed);
      at.ego.pose.x = last_ego_.pose.x + u * (scene.ego.pose.x - last_ego_.pose.x);
      at.ego.pose.y = last_ego_.pose.y + u * (scene.ego.pose.y - last_ego_.pose.y);
      at.ego.pose.yaw = last_ego_.pose.yaw + u * wrapAngle(scene.ego.pose.yaw - last_ego_.pose.yaw);
      at.ego_box = interpolateBox(last_ego_box_, scene.ego_box, u);
      Agent moved = a;
      moved.box = interpolateBox(last->second, a.box, u);
      if (!boxesOverlap(at.ego_box, moved.box)) continue;
      collided_.insert(a.id);
      events.push_back(classifyCollision(at, moved, ego_lane_of(at.ego_box)));
      break;
    }
  }
  have_last_ = true;
  last_time_ = scene.time;
  last_ego_ = scene.ego;
  last_ego_box_ = scene.ego_box;
  last_agents_.clear();
  for (const Agent& a : scene.agents) last_agents_.emplace(a.id, a.box);
  return events;
}

}  // namespace invd
