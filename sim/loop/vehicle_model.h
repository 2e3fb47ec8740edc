// The ego's kinematic bicycle model (rear-axle reference) and the plan-tracking controller:
// pure pursuit laterally, PI on the plan's speed profile longitudinally (towards 0 and then
// holding still when the plan commits to a stop).
#pragma once

#include "planner/planner.h"

namespace invd {

struct VehicleLimits {
  double max_steer = 0.6;       // rad at the front wheels
  double max_steer_rate = 1.0;  // rad/s
  double max_accel = 3.0;       // m/s^2
  double max_decel = 8.0;       // m/s^2 (positive)
};

struct ControllerConfig {
  double lookahead_min = 4.0;   // m
  double lookahead_time = 0.8;  // s, lookahead = max(min, time * speed)
  double speed_gain = 1.2;      // 1/s on the speed error
  double position_gain = 0.4;   // 1/s^2 on the along-plan position error
  double integral_gain = 0.1;
};

struct Control {
  double steer = 0;  // rad
  double accel = 0;  // m/s^2
};

// One step of the kinematic bicycle with the limits applied to the command.
EgoState stepBicycle(const EgoState& s, const Control& c, double dt, double wheelbase,
                     const VehicleLimits& limits);

class PlanTracker {
 public:
  PlanTracker(const ControllerConfig& config, double wheelbase)
      : config_(config), wheelbase_(wheelbase) {}
  // Stores the plan's chosen mode in the world frame of the pose it was planned from.
  void setPlan(const Plan& plan, const EgoState& at, double time);
  Control control(const EgoState& now, double time, double dt);

 private:
  // Planned speed and its slope at time tau after the plan was made.
  std::pair<double, double> speedProfile(double tau) const;

  ControllerConfig config_;
  double wheelbase_;
  Polyline world_;                         // the planned pose at plan time first
  std::vector<double> s_;                  // arc lengths of world_
  std::vector<double> speed_t_, speed_v_;  // the plan's speed profile: (time, speed) knots
  double plan_time_ = 0, dt_ = 0.5;
  double integral_ = 0;
  bool has_plan_ = false;
  bool stop_ = false;  // Plan::stop of the current plan
};

}  // namespace invd
