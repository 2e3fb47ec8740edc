// Hand-made RunRecords for the metrics tests: straight runs, braking runs, yaw-rate profiles.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

#include "sim/metrics/records.h"

namespace invd::testing {

// n ticks, dt apart, along +x at speed v(t) with yaw rate r(t) (Euler-integrated); route
// progress is the distance driven; the route ends at the last tick and is completed.
inline RunRecord makeRun(int n, const std::function<double(double)>& v,
                         const std::function<double(double)>& r = nullptr, double dt = 0.1) {
  RunRecord run;
  run.dt = dt;
  run.duration = n * dt;
  double x = 0, y = 0, yaw = 0, s = 0;
  for (int i = 0; i < n; ++i) {
    TickRecord t;
    t.time = i * dt;
    if (i > 0) {
      const double vp = v(t.time - dt);
      x += vp * std::cos(yaw) * dt;
      y += vp * std::sin(yaw) * dt;
      s += vp * dt;
      if (r) yaw += r(t.time - dt) * dt;
    }
    t.ego_pose = {x, y, yaw};
    t.speed = v(t.time);
    t.route_progress = s;
    run.ticks.push_back(t);
  }
  run.route_length = s;
  run.route_completed = true;
  return run;
}

inline RunRecord straightRun(int n = 100, double speed = 10.0) {
  return makeRun(n, [speed](double) { return speed; });
}

// Cruise at v0, brake at `decel` (> 0) from t_brake until standstill.
inline RunRecord brakeRun(int n, double v0, double decel, double t_brake) {
  return makeRun(n,
                 [=](double t) { return std::max(0.0, v0 - decel * std::max(0.0, t - t_brake)); });
}

}  // namespace invd::testing
