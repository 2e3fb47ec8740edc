#include "sim/world/frames.h"

#include <cmath>

namespace invd {

double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

double sumoAngleToYaw(double angle_deg) { return wrapAngle((90.0 - angle_deg) * kPi / 180.0); }

double yawToSumoAngle(double yaw) {
  double a = 90.0 - yaw * 180.0 / kPi;
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

Vec2 worldToEgo(const Pose2& ego, const Vec2& p) {
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  const Vec2 d = p - ego.position();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Vec2 egoToWorld(const Pose2& ego, const Vec2& p) {
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  return {ego.x + c * p.x() - s * p.y(), ego.y + s * p.x() + c * p.y()};
}

Pose2 worldToEgo(const Pose2& ego, const Pose2& p) {
  const Vec2 q = worldToEgo(ego, p.position());
  return {q.x(), q.y(), wrapAngle(p.yaw - ego.yaw)};
}

Box2 egoBox(const Pose2& rear_axle, const EgoGeometry& g) {
  const Vec2 c = egoToWorld(rear_axle, Vec2(g.rear_axle_to_centre, 0.0));
  return {c.x(), c.y(), rear_axle.yaw, g.length, g.width};
}

}  // namespace invd
