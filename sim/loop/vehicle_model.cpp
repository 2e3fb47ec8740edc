#include "sim/loop/vehicle_model.h"

#include <algorithm>
#include <cmath>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {

EgoState stepBicycle(const EgoState& s, const Control& c, double dt, double wheelbase,
                     const VehicleLimits& limits) {
  EgoState n = s;
  const double max_change = limits.max_steer_rate * dt;
  n.steer = std::clamp(std::clamp(c.steer, s.steer - max_change, s.steer + max_change),
                       -limits.max_steer, limits.max_steer);
  double a = std::clamp(c.accel, -limits.max_decel, limits.max_accel);
  if (s.speed + a * dt < 0) a = -s.speed / dt;  // stop, never reverse
  n.speed = s.speed + a * dt;
  n.accel = a;
  const double v_mid = 0.5 * (s.speed + n.speed);
  const double yaw_rate = v_mid * std::tan(n.steer) / wheelbase;
  const double yaw_mid = s.pose.yaw + 0.5 * yaw_rate * dt;
  n.pose.x = s.pose.x + v_mid * std::cos(yaw_mid) * dt;
  n.pose.y = s.pose.y + v_mid * std::sin(yaw_mid) * dt;
  n.pose.yaw = wrapAngle(s.pose.yaw + yaw_rate * dt);
  n.yaw_rate = yaw_rate;
  return n;
}

void PlanTracker::setPlan(const Plan& plan, const EgoState& at, double time) {
  world_.clear();
  world_.push_back(at.pose.position());
  if (!plan.modes.empty())
    for (const Vec2& p : plan.best().points) world_.push_back(egoToWorld(at.pose, p));
  s_ = arcLengths(world_);
  plan_time_ = time;
  dt_ = plan.dt;
  has_plan_ = world_.size() >= 2;
  stop_ = plan.stop;
  if (stop_) integral_ = 0;
  // Segment k's mean speed belongs to its mid-time; the plan starts at the current speed.
  speed_t_ = {0.0};
  speed_v_ = {at.speed};
  for (size_t k = 0; k + 1 < s_.size(); ++k) {
    speed_t_.push_back((double(k) + 0.5) * dt_);
    speed_v_.push_back((s_[k + 1] - s_[k]) / dt_);
  }
}

std::pair<double, double> PlanTracker::speedProfile(double tau) const {
  if (speed_t_.size() < 2) return {speed_v_.empty() ? 0.0 : speed_v_[0], 0.0};
  if (tau >= speed_t_.back()) return {speed_v_.back(), 0.0};
  size_t i = 0;
  while (i + 2 < speed_t_.size() && speed_t_[i + 1] <= tau) ++i;
  const double slope = (speed_v_[i + 1] - speed_v_[i]) / (speed_t_[i + 1] - speed_t_[i]);
  return {speed_v_[i] + slope * (tau - speed_t_[i]), slope};
}

Control PlanTracker::control(const EgoState& now, double time, double dt) {
  Control c;
  if (!has_plan_) {
    c.accel = -now.speed / std::max(dt, 1e-3);
    return c;
  }
  // Longitudinal: the plan's speed at this moment and its position along the plan.
  const double tau = std::max(0.0, time - plan_time_);
  const auto posAt = [&](double t) {
    const double k = t / dt_;
    const size_t i = std::min(size_t(k), s_.size() - 2);
    const double f = std::clamp(k - double(i), 0.0, 1.0);
    return s_[i] + f * (s_[i + 1] - s_[i]);
  };
  const double horizon = dt_ * double(s_.size() - 1);
  auto [v_ref, a_ff] = speedProfile(tau + dt);
  const auto here = project(world_, s_, now.pose.position());
  double pos_err = std::clamp(posAt(std::min(tau, horizon)) - here.s, -5.0, 5.0);
  if (stop_) v_ref = a_ff = pos_err = 0;  // a committed stop: only the speed error, towards 0
  const double speed_err = v_ref - now.speed;
  if (!stop_) integral_ = std::clamp(integral_ + speed_err * dt, -5.0, 5.0);
  c.accel = a_ff + config_.speed_gain * speed_err + config_.position_gain * pos_err +
            config_.integral_gain * integral_;
  if (v_ref < 0.05 && now.speed < 0.3) c.accel = -now.speed / std::max(dt, 1e-3);  // hold still
  // Lateral: pure pursuit towards the point one lookahead ahead along the plan.
  const double lookahead = std::max(config_.lookahead_min, config_.lookahead_time * now.speed);
  const Vec2 target = pointAt(world_, s_, here.s + lookahead);
  const Vec2 local = worldToEgo(now.pose, target);
  const double ld2 = std::max(local.squaredNorm(), 1e-6);
  if (s_.back() - here.s > 0.2 || local.x() > 0.5)
    c.steer = std::atan(2.0 * wheelbase_ * local.y() / ld2);
  else
    c.steer = now.steer;
  return c;
}

}  // namespace invd
