#include "sim/loop/vehicle_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/frames.h"

namespace invd {
namespace {

TEST(Bicycle, RespectsLimitsAndNeverReverses) {
  VehicleLimits lim;
  EgoState s;
  s.speed = 1.0;
  const EgoState n = stepBicycle(s, {1.0, -20.0}, 0.1, 2.588, lim);
  EXPECT_NEAR(n.steer, lim.max_steer_rate * 0.1, 1e-12);  // steering rate limited
  EXPECT_GE(n.speed, 0.0);
  EXPECT_LE(s.speed - n.speed, lim.max_decel * 0.1 + 1e-12);
  EgoState fast;
  fast.speed = 10;
  EXPECT_NEAR(stepBicycle(fast, {0, 50}, 0.1, 2.588, lim).accel, lim.max_accel, 1e-12);
}

TEST(Bicycle, ConstantSteerDrivesACircle) {
  VehicleLimits lim;
  lim.max_steer_rate = 100;
  EgoState s;
  s.speed = 5;
  const double steer = 0.2, L = 2.588;
  for (int i = 0; i < 200; ++i) s = stepBicycle(s, {steer, 0}, 0.05, L, lim);
  const double radius = L / std::tan(steer);
  const Vec2 centre(0, radius);
  EXPECT_NEAR((s.pose.position() - centre).norm(), radius, 0.05);
}

// The tracker follows a circular route: plans are arcs of the circle ahead at 8 m/s, replanned
// every 0.5 s from the current pose, as the closed loop does.
TEST(PlanTracker, TracksACircleWithSmallError) {
  const double R = 30, v = 8, L = 2.588;
  ControllerConfig cfg;
  PlanTracker tracker(cfg, L);
  VehicleLimits lim;
  EgoState s;
  s.pose = {R, 0, kPi / 2};
  s.speed = v;
  double max_err = 0;
  for (int tick = 0; tick < 300; ++tick) {
    const double t = tick * 0.1;
    if (tick % 5 == 0) {
      const double a0 = std::atan2(s.pose.y, s.pose.x);
      Plan p;
      Trajectory traj;
      for (int k = 1; k <= 6; ++k) {
        const double a = a0 + v * 0.5 * k / R;
        traj.points.push_back(worldToEgo(s.pose, Vec2(R * std::cos(a), R * std::sin(a))));
      }
      p.modes.push_back(traj);
      tracker.setPlan(p, s, t);
    }
    s = stepBicycle(s, tracker.control(s, t, 0.1), 0.1, L, lim);
    if (tick > 50) max_err = std::max(max_err, std::abs(s.pose.position().norm() - R));
  }
  EXPECT_LT(max_err, 0.3);
  EXPECT_NEAR(s.speed, v, 0.3);
}

TEST(PlanTracker, BrakesToAStopOnAStoppingPlan) {
  PlanTracker tracker(ControllerConfig{}, 2.588);
  EgoState s;
  s.speed = 10;
  Plan p;
  Trajectory traj;
  for (double x : {4.0, 6.5, 7.5, 7.8, 7.9, 7.9}) traj.points.emplace_back(x, 0.0);
  p.modes.push_back(traj);
  tracker.setPlan(p, s, 0);
  for (int tick = 0; tick < 40; ++tick)
    s = stepBicycle(s, tracker.control(s, tick * 0.1, 0.1), 0.1, 2.588, VehicleLimits{});
  EXPECT_LT(s.speed, 0.3);
  EXPECT_LT(s.pose.x, 10.0);
}

// A plan that keeps a few centimetres of motion every step, replanned every 0.5 s from where the
// ego stands, creeps on; the same plan committed to a stop (Plan::stop) holds still.
TEST(PlanTracker, ACommittedStopHoldsWhereACreepingPlanCreeps) {
  for (bool stop : {false, true}) {
    PlanTracker tracker(ControllerConfig{}, 2.588);
    EgoState s;
    s.speed = 1.0;
    for (int tick = 0; tick < 200; ++tick) {
      if (tick % 5 == 0) {
        Plan p;
        Trajectory traj;
        for (int k = 1; k <= 6; ++k) traj.points.emplace_back(0.1 * k, 0.0);  // 0.2 m/s
        p.modes.push_back(traj);
        p.stop = stop;
        tracker.setPlan(p, s, tick * 0.1);
      }
      s = stepBicycle(s, tracker.control(s, tick * 0.1, 0.1), 0.1, 2.588, VehicleLimits{});
    }
    if (stop) {
      EXPECT_LT(s.pose.x, 1.0);  // braked from 1 m/s and held
      EXPECT_EQ(s.speed, 0.0);
    } else {
      EXPECT_GT(s.pose.x, 3.0);  // 20 s of creeping at about 0.2 m/s
    }
  }
}

}  // namespace
}  // namespace invd
