// The ego's motion between two planning ticks by dead reckoning from what every Observation and
// dataset sample holds (time, speed, yaw rate): how the temporal BEV input (temporal_bev) moves the
// previous tick's features into the current ego frame. Torch-free.
#pragma once

#include <cmath>

namespace invd {

// A previous BEV older than this is not fused (the first tick, a gap in a rollout).
constexpr double kMaxTemporalGap = 1.0;  // s

// The current ego pose in the previous ego frame (x forward, y left, yaw counter-clockwise).
struct EgoMotion {
  double dx = 0, dy = 0, dyaw = 0;
};

struct OdometryReading {
  double time = 0, speed = 0, yaw_rate = 0;
};

// Trapezoidal speed and yaw rate over the interval, along the circular arc they describe (exact
// for constant speed and yaw rate: the chord of the arc, at half the heading change).
inline EgoMotion deadReckoning(const OdometryReading& prev, const OdometryReading& cur) {
  const double dt = cur.time - prev.time;
  const double arc = 0.5 * dt * (prev.speed + cur.speed);
  const double dyaw = 0.5 * dt * (prev.yaw_rate + cur.yaw_rate);
  const double half = 0.5 * dyaw;
  const double chord = std::abs(half) < 1e-9 ? arc : arc * std::sin(half) / half;
  return {chord * std::cos(half), chord * std::sin(half), dyaw};
}

// Whether a reading at `prev` can serve as the previous tick of one at `cur`.
inline bool temporalPredecessor(const OdometryReading& prev, const OdometryReading& cur) {
  const double dt = cur.time - prev.time;
  return dt > 1e-6 && dt <= kMaxTemporalGap + 1e-6;
}

}  // namespace invd
