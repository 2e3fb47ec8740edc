#include "planner/baselines.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {
namespace {

constexpr int kSteps = 6;

// Something the ego must stay behind, at arc length `s` (its rear) moving at `speed` along the
// path.
struct Obstacle {
  double s;
  double speed;
};

double idmAccel(const IdmConfig& c, double v, double v0, double gap, double lead_speed) {
  const double free = 1.0 - std::pow(v / std::max(v0, 0.1), 4);
  if (gap >= 1e8) return c.max_accel * free;
  const double dv = v - lead_speed;
  const double desired =
      c.min_gap +
      std::max(0.0, v * c.time_headway + v * dv / (2 * std::sqrt(c.max_accel * c.comfort_decel)));
  return c.max_accel * (free - std::pow(desired / std::max(gap, 0.1), 2));
}

// Speed allowed at the current position so the ego can slow to the curve speed further on.
double curveSpeedLimit(const RoutePath& path, double s, double v, const IdmConfig& c) {
  double limit = 1e9;
  const double reach = std::max(30.0, v * 4.0);
  for (double d = 0; d <= reach; d += 2.0) {
    const double at = std::min(s + d, path.length());
    const double k = std::abs(curvatureAt(path.points, path.s, at, 4.0));
    const double v_curve = k > 1e-4 ? std::sqrt(c.max_lateral_accel / k) : 1e9;
    limit = std::min(limit, std::sqrt(v_curve * v_curve + 2.0 * c.comfort_decel * d));
  }
  return limit;
}

std::vector<Obstacle> obstaclesAhead(const Scene& scene, double front_s) {
  const RoutePath& path = *scene.route;
  std::vector<Obstacle> out;
  const Vec2 ego = scene.ego.pose.position();
  const double half_ego = 0.5 * scene.ego_geometry.width;
  for (const Agent& a : scene.agents) {
    if ((a.box.centre() - ego).norm() > 90) continue;
    const bool vulnerable = isVulnerable(a.cls);
    const double margin = vulnerable ? 1.2 : 0.4;
    // The agent now and where it will be under constant velocity: the first pose inside the
    // ego corridor counts (covers cut-ins, crossing pedestrians and crossing traffic).
    for (double t = 0; t <= 3.0; t += 0.5) {
      const Vec2 p = a.box.centre() + t * a.velocity;
      const auto pr = project(path.points, path.s, p);
      if (pr.s < front_s - 0.5 * a.box.length || pr.s > front_s + 80) {
        if (t == 0) break;
        continue;
      }
      if (pr.s >= path.length() + 1.0) continue;
      if (std::abs(pr.lateral) > half_ego + 0.5 * a.box.width + margin) continue;
      if (t > 0 && a.speed < 0.5) break;
      const double heading = headingAt(path.points, path.s, pr.s);
      const Vec2 dir(std::cos(heading), std::sin(heading));
      const double along = a.velocity.dot(dir);
      // Crossing or oncoming agents are treated as standing where they meet the path.
      const double speed = (t == 0 && along > 0 && !vulnerable) ? along : 0.0;
      out.push_back({pr.s - 0.5 * a.box.length, speed});
      break;
    }
  }
  for (const StopLine& sl : scene.stop_lines) {
    if (sl.s < front_s - 0.5) continue;
    const double v = scene.ego.speed;
    const bool can_stop = sl.s - front_s > v * v / (2 * 3.5);
    if (sl.state == LightState::red || (sl.state == LightState::yellow && can_stop))
      out.push_back({sl.s + 1.5, 0.0});  // stop just before the line (min_gap is added)
  }
  return out;
}

double speedLimitAt(const RoutePath& path, double s) {
  auto it = std::upper_bound(path.s.begin(), path.s.end(), s);
  const size_t i = it == path.s.begin() ? 0 : size_t(it - path.s.begin()) - 1;
  return path.speed_limit[std::min(i, path.speed_limit.size() - 1)];
}

Trajectory alongPath(const Scene& scene, const std::vector<double>& future_s) {
  Trajectory t;
  const RoutePath& path = *scene.route;
  for (double s : future_s)
    t.points.push_back(worldToEgo(scene.ego.pose, pointAt(path.points, path.s, s)));
  t.score = 1;
  return t;
}

}  // namespace

Plan ConstantVelocityPlanner::plan(const Observation& obs) {
  Trajectory t;
  for (int k = 1; k <= kSteps; ++k) t.points.emplace_back(obs.speed * 0.5 * k, 0.0);
  t.score = 1;
  Plan p;
  p.modes.push_back(t);
  return p;
}

Plan IdmPlanner::planWithScene(const Observation&, const Scene& scene) {
  if (!scene.route) throw std::logic_error("idm needs the route (privileged)");
  const RoutePath& path = *scene.route;
  const double offset = scene.ego_geometry.frontOffset();
  double s = scene.route_progress;
  double v = scene.ego.speed;
  std::vector<Obstacle> obstacles = obstaclesAhead(scene, s + offset);
  std::vector<double> future;
  const double step = 0.1;
  const int per_point = int(std::lround(config_.dt / step));
  for (int i = 1; i <= kSteps * per_point; ++i) {
    const double t = i * step;
    const double front = s + offset;
    double gap = 1e9, lead_speed = 0;
    for (const auto& o : obstacles) {
      const double g = o.s + o.speed * t - front;
      if (g > -1.0 && g < gap) {
        gap = std::max(g, 0.0);
        lead_speed = o.speed;
      }
    }
    const double v0 = std::min(speedLimitAt(path, s), curveSpeedLimit(path, s, v, config_));
    double a = idmAccel(config_, v, v0, gap, lead_speed);
    a = std::clamp(a, -8.0, config_.max_accel);
    const double v_next = std::max(0.0, v + a * step);
    s += 0.5 * (v + v_next) * step;
    v = v_next;
    if (i % per_point == 0) future.push_back(s);
  }
  Plan p;
  p.dt = config_.dt;
  p.modes.push_back(alongPath(scene, future));
  return p;
}

}  // namespace invd
