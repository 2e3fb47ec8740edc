#include "sim/metrics/motion_profile.h"

#include <algorithm>
#include <cmath>

#include "sim/world/frames.h"

namespace invd {

std::vector<double> smooth(const std::vector<double>& x, int window) {
  const int n = static_cast<int>(x.size());
  const int half = std::max(0, window / 2);
  std::vector<double> out(x.size());
  for (int i = 0; i < n; ++i) {
    const int h = std::min({half, i, n - 1 - i});  // symmetric, shrinking at the ends
    double sum = 0;
    for (int k = i - h; k <= i + h; ++k) sum += x[k];
    out[i] = sum / (2 * h + 1);
  }
  return out;
}

std::vector<double> derivative(const std::vector<double>& x, double dt) {
  const size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2 || dt <= 0) return d;
  d[0] = (x[1] - x[0]) / dt;
  d[n - 1] = (x[n - 1] - x[n - 2]) / dt;
  for (size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - x[i - 1]) / (2 * dt);
  return d;
}

MotionProfile motionProfile(const std::vector<TickRecord>& ticks, double dt) {
  MotionProfile m;
  const size_t n = ticks.size();
  if (n == 0) return m;
  if (dt <= 0) dt = n > 1 ? (ticks.back().time - ticks.front().time) / (n - 1) : 0.1;
  std::vector<double> v(n), yaw(n);
  for (size_t i = 0; i < n; ++i) {
    v[i] = ticks[i].speed;
    yaw[i] = i == 0 ? ticks[0].ego_pose.yaw
                    : yaw[i - 1] + wrapAngle(ticks[i].ego_pose.yaw - ticks[i - 1].ego_pose.yaw);
  }
  m.speed = smooth(v);
  m.yaw = smooth(yaw);
  m.lon_accel = derivative(m.speed, dt);
  m.lon_jerk = derivative(smooth(m.lon_accel), dt);
  m.yaw_rate = derivative(m.yaw, dt);
  m.yaw_accel = derivative(smooth(m.yaw_rate), dt);
  m.lat_accel.resize(n);
  std::vector<double> ax(n), ay(n);
  for (size_t i = 0; i < n; ++i) {
    m.lat_accel[i] = m.speed[i] * m.yaw_rate[i];
    const double c = std::cos(m.yaw[i]), s = std::sin(m.yaw[i]);
    ax[i] = m.lon_accel[i] * c - m.lat_accel[i] * s;
    ay[i] = m.lon_accel[i] * s + m.lat_accel[i] * c;
  }
  const std::vector<double> jx = derivative(smooth(ax), dt), jy = derivative(smooth(ay), dt);
  m.jerk.resize(n);
  for (size_t i = 0; i < n; ++i) m.jerk[i] = std::hypot(jx[i], jy[i]);
  return m;
}

std::vector<bool> comfortableTicks(const MotionProfile& m, const ComfortBounds& b) {
  std::vector<bool> ok(m.speed.size());
  for (size_t i = 0; i < ok.size(); ++i) {
    ok[i] = m.lon_accel[i] >= b.min_lon_accel && m.lon_accel[i] <= b.max_lon_accel &&
            std::abs(m.lat_accel[i]) <= b.max_abs_lat_accel &&
            std::abs(m.yaw_rate[i]) <= b.max_abs_yaw_rate &&
            std::abs(m.yaw_accel[i]) <= b.max_abs_yaw_accel &&
            std::abs(m.lon_jerk[i]) <= b.max_abs_lon_jerk && std::abs(m.jerk[i]) <= b.max_abs_jerk;
  }
  return ok;
}

}  // namespace invd
