#include "sim/loop/plan_check.h"

#include <cmath>
#include <cstdio>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {

std::string planFault(const Plan& plan) {
  char buf[160];
  if (plan.modes.empty()) return "the plan has no mode";
  if (plan.chosen < 0 || size_t(plan.chosen) >= plan.modes.size()) {
    std::snprintf(buf, sizeof buf, "chosen mode %d of %zu modes", plan.chosen, plan.modes.size());
    return buf;
  }
  if (!std::isfinite(plan.dt) || plan.dt <= 0) {
    std::snprintf(buf, sizeof buf, "dt %g: plan times must increase", plan.dt);
    return buf;
  }
  const auto& pts = plan.best().points;
  if (pts.size() < 2) {
    std::snprintf(buf, sizeof buf, "%zu point(s); a plan needs at least 2", pts.size());
    return buf;
  }
  Vec2 prev(0, 0);
  for (size_t k = 0; k < pts.size(); ++k) {
    const Vec2& p = pts[k];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      std::snprintf(buf, sizeof buf, "point %zu is not finite", k);
      return buf;
    }
    if (p.norm() > kMaxPlanReach) {
      std::snprintf(buf, sizeof buf, "point %zu lies %.0f m away (limit %.0f m)", k, p.norm(),
                    kMaxPlanReach);
      return buf;
    }
    const double v = (p - prev).norm() / plan.dt;
    if (v > kMaxPlanSpeed) {
      std::snprintf(buf, sizeof buf, "step %zu asks for %.1f m/s (limit %.0f m/s)", k, v,
                    kMaxPlanSpeed);
      return buf;
    }
    prev = p;
  }
  return "";
}

Plan brakePlan(const Scene& scene, double decel, double dt, int points) {
  const Pose2& ego = scene.ego.pose;
  const double v0 = std::max(0.0, scene.ego.speed), a = std::max(decel, 0.1);
  bool on_lane = false;
  if (scene.route && scene.route->points.size() >= 2) {
    const Vec2 here = pointAt(scene.route->points, scene.route->s, scene.route_progress);
    on_lane = (here - ego.position()).norm() <= 3.0;
  }
  Trajectory t;
  t.score = 1;
  for (int k = 1; k <= points; ++k) {
    const double time = std::min(k * dt, v0 / a);
    const double d = v0 * time - 0.5 * a * time * time;
    if (on_lane) {
      const double s = std::min(scene.route_progress + d, scene.route->length());
      t.points.push_back(worldToEgo(ego, pointAt(scene.route->points, scene.route->s, s)));
    } else {
      t.points.emplace_back(d, 0.0);
    }
  }
  Plan plan;
  plan.dt = dt;
  plan.modes.push_back(std::move(t));
  return plan;
}

}  // namespace invd
