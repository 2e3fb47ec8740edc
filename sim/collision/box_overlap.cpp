#include "sim/collision/box_overlap.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

#include <algorithm>
#include <cmath>

#include "sim/world/frames.h"

namespace invd {
namespace {

constexpr double kMinSide = 0.05;  // FCL boxes need some thickness

fcl::Transform3d transformOf(const Box2& b, const Vec2& origin) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() << b.x - origin.x(), b.y - origin.y(), 0.0;
  t.linear() = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

}  // namespace

double halfDiagonal(const Box2& b) { return 0.5 * std::hypot(b.length, b.width); }

bool boxesOverlapFcl(const Box2& a, const Box2& b) {
  const fcl::Boxd ga(std::max(a.length, kMinSide), std::max(a.width, kMinSide),
                     kCollisionBoxHeight);
  const fcl::Boxd gb(std::max(b.length, kMinSide), std::max(b.width, kMinSide),
                     kCollisionBoxHeight);
  // Work relative to a's centre: network coordinates can be kilometres from the origin.
  const Vec2 origin = a.centre();
  const fcl::CollisionRequestd request;  // one contact, no contact details
  fcl::CollisionResultd result;
  return fcl::collide(&ga, transformOf(a, origin), &gb, transformOf(b, origin), request, result) >
         0;
}

bool boxesOverlap(const Box2& a, const Box2& b) {
  const double r = halfDiagonal(a) + halfDiagonal(b);
  if ((a.centre() - b.centre()).squaredNorm() > r * r) return false;
  return boxesOverlapFcl(a, b);
}

bool segmentIntersectsBox(const Vec2& p0, const Vec2& p1, const Box2& b) {
  // Liang-Barsky clipping of the segment in the box frame.
  const Pose2 frame{b.x, b.y, b.yaw};
  const Vec2 q0 = worldToEgo(frame, p0);
  const Vec2 d = worldToEgo(frame, p1) - q0;
  const double half[2] = {0.5 * b.length, 0.5 * b.width};
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(q0[i]) > half[i]) return false;
      continue;
    }
    double ta = (-half[i] - q0[i]) / d[i], tb = (half[i] - q0[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

bool isBehind(const Pose2& rear_axle, const Vec2& p, double angle_tolerance_deg) {
  const Vec2 q = worldToEgo(rear_axle, p);
  if (q.squaredNorm() < 1e-18) return false;  // on the axle: relative angle 0
  return std::atan2(std::abs(q.y()), q.x()) > angle_tolerance_deg * kPi / 180.0;
}

Vec2 agentVelocity(const Agent& a) {
  if (a.velocity.squaredNorm() > 0) return a.velocity;
  return a.speed * Vec2(std::cos(a.box.yaw), std::sin(a.box.yaw));
}

}  // namespace invd
