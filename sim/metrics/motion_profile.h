// Ego motion derivatives for the comfort and oscillation figures (METRICS.md): finite differences
// of the recorded pose/speed series after a centred moving-average smoothing.
#pragma once

#include <vector>

#include "sim/metrics/records.h"

namespace invd {

// Samples per smoothing window: 5 ticks (0.5 s at the 0.1 s sim step), as nuPlan's
// approximate_derivatives window. The window shrinks symmetrically at the ends, so a linear
// signal is left unchanged everywhere.
constexpr int kSmoothingWindow = 5;

// One value per tick.
struct MotionProfile {
  std::vector<double> speed;      // smoothed, m/s
  std::vector<double> yaw;        // unwrapped and smoothed, rad
  std::vector<double> lon_accel;  // m/s^2
  std::vector<double> lat_accel;  // speed * yaw_rate, m/s^2, positive to the left
  std::vector<double> yaw_rate;   // rad/s
  std::vector<double> yaw_accel;  // rad/s^2
  std::vector<double> lon_jerk;   // m/s^3
  std::vector<double> jerk;       // magnitude of the derivative of the planar accel vector, m/s^3
};

// Centred moving average; window is odd and >= 1.
std::vector<double> smooth(const std::vector<double>& x, int window = kSmoothingWindow);
// Central differences inside, one-sided at the ends; a single sample has derivative 0.
std::vector<double> derivative(const std::vector<double>& x, double dt);

// dt <= 0 takes the mean spacing of the tick times. Every derivative is taken of a smoothed
// signal: a_lon = d/dt smooth(v), jerk_lon = d/dt smooth(a_lon), likewise for yaw.
MotionProfile motionProfile(const std::vector<TickRecord>& ticks, double dt);

// nuPlan's comfort bounds (METRICS.md).
struct ComfortBounds {
  double min_lon_accel = -4.05, max_lon_accel = 2.40;
  double max_abs_lat_accel = 4.89;
  double max_abs_yaw_rate = 0.95;
  double max_abs_yaw_accel = 1.93;
  double max_abs_lon_jerk = 4.13;
  double max_abs_jerk = 8.37;
};

// Per tick: true when every bound holds.
std::vector<bool> comfortableTicks(const MotionProfile& m, const ComfortBounds& b = {});

}  // namespace invd
