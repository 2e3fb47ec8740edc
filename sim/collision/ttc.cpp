#include "sim/collision/ttc.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/collision/box_overlap.h"

namespace invd {
namespace {

// Time interval [t0, t1] in which |d + w t| <= r; false when empty.
bool circleContactInterval(const Vec2& d, const Vec2& w, double r, double* t0, double* t1) {
  const double a = w.squaredNorm(), b = 2 * d.dot(w), c = d.squaredNorm() - r * r;
  if (a < 1e-12) {
    if (c > 0) return false;
    *t0 = -std::numeric_limits<double>::infinity();
    *t1 = std::numeric_limits<double>::infinity();
    return true;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return false;
  const double sq = std::sqrt(disc);
  *t0 = (-b - sq) / (2 * a);
  *t1 = (-b + sq) / (2 * a);
  return true;
}

Box2 moved(const Box2& b, const Vec2& v, double t) {
  Box2 m = b;
  m.x += v.x() * t;
  m.y += v.y() * t;
  return m;
}

}  // namespace

double timeToCollision(const Scene& scene, double horizon, double step) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (scene.ego.speed < kTtcStoppedSpeed || step <= 0) return kInf;
  const Box2& ego = scene.ego_box;
  const Vec2 ve = scene.ego.speed * Vec2(std::cos(ego.yaw), std::sin(ego.yaw));
  const int steps = static_cast<int>(std::floor(horizon / step + 1e-9));
  const double re = halfDiagonal(ego);
  int best = steps + 1;  // first colliding grid index so far
  for (const Agent& a : scene.agents) {
    const double r = re + halfDiagonal(a.box);
    const Vec2 va = agentVelocity(a);
    const Vec2 d = a.box.centre() - ego.centre();
    if (d.norm() > (ve.norm() + va.norm()) * horizon + r) continue;
    double t0, t1;
    if (!circleContactInterval(d, va - ve, r, &t0, &t1) || t1 < step - 1e-9) continue;
    if (isBehind(scene.ego.pose, a.box.centre())) continue;
    if (t0 <= 0 && boxesOverlapFcl(ego, a.box)) continue;  // colliding now
    const int k0 = static_cast<int>(std::ceil(std::max(t0, step) / step - 1e-9));
    const int k1 = std::min(
        best - 1, static_cast<int>(std::floor(std::min(t1, horizon + step) / step + 1e-9)));
    for (int k = k0; k <= k1; ++k) {
      const double t = k * step;
      if (boxesOverlapFcl(moved(ego, ve, t), moved(a.box, va, t))) {
        best = k;
        break;
      }
    }
  }
  return best <= steps ? best * step : kInf;
}

}  // namespace invd
