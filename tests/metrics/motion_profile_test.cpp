#include "sim/metrics/motion_profile.h"

#include <gtest/gtest.h>

#include "sim/world/frames.h"
#include "tests/metrics/run_builders.h"

namespace invd {
namespace {

using testing::makeRun;

TEST(MetricsMotionProfile, SmoothKeepsLinearSignalsAndShrinksAtEnds) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 5};
  EXPECT_EQ(smooth(x), x);
  // Window 5 at i = 2 averages 0,0,9,0,0 -> 1.8; i = 1 uses 3 samples (0,0,9) -> 3; i = 0 itself.
  const std::vector<double> spike = smooth({0, 0, 9, 0, 0});
  EXPECT_DOUBLE_EQ(spike[0], 0);
  EXPECT_DOUBLE_EQ(spike[1], 3);
  EXPECT_DOUBLE_EQ(spike[2], 1.8);
}

TEST(MetricsMotionProfile, DerivativeCentralInsideOneSidedAtEnds) {
  const std::vector<double> d = derivative({0, 1, 4, 9}, 1.0);
  EXPECT_EQ(d, (std::vector<double>{1, 2, 4, 5}));
  EXPECT_EQ(derivative({3}, 0.1), std::vector<double>{0});
}

TEST(MetricsMotionProfile, ConstantTurnGivesLateralAccelSpeedTimesYawRate) {
  // v = 10 m/s, yaw rate 0.3 rad/s: a_lat = 3 m/s^2 everywhere, no longitudinal accel.
  const RunRecord run = makeRun(
      50, [](double) { return 10.0; }, [](double) { return 0.3; });
  const MotionProfile m = motionProfile(run.ticks, run.dt);
  for (size_t i = 0; i < run.ticks.size(); ++i) {
    EXPECT_NEAR(m.yaw_rate[i], 0.3, 1e-9);
    EXPECT_NEAR(m.lat_accel[i], 3.0, 1e-8);
    EXPECT_NEAR(m.lon_accel[i], 0.0, 1e-9);
    EXPECT_NEAR(m.yaw_accel[i], 0.0, 1e-8);
    // The accel vector (3 m/s^2) turns at 0.3 rad/s: |jerk| = 0.9 m/s^3.
    if (i >= 3 && i + 3 < run.ticks.size()) {
      EXPECT_NEAR(m.jerk[i], 0.9, 1e-2);
    }
  }
}

TEST(MetricsMotionProfile, YawUnwrapsAcrossPi) {
  // Turning left through yaw = pi at 0.5 rad/s must not produce a -2 pi jump.
  RunRecord run = makeRun(
      40, [](double) { return 5.0; }, [](double) { return 0.5; });
  for (auto& t : run.ticks) t.ego_pose.yaw = std::remainder(t.ego_pose.yaw + 2.9, 2 * kPi);
  const MotionProfile m = motionProfile(run.ticks, run.dt);
  for (double r : m.yaw_rate) EXPECT_NEAR(r, 0.5, 1e-9);
}

TEST(MetricsMotionProfile, BoundsAreNuPlans) {
  MotionProfile m;
  m.speed = {0, 0, 0};
  m.lon_accel = {-4.05, -4.06, 2.41};
  m.lat_accel = m.yaw_rate = m.yaw_accel = m.lon_jerk = m.jerk = {0, 0, 0};
  EXPECT_EQ(comfortableTicks(m), (std::vector<bool>{true, false, false}));
  m.lon_accel = {0, 0, 0};
  m.jerk = {8.37, 8.38, 0};
  m.lon_jerk = {0, 0, -4.14};
  EXPECT_EQ(comfortableTicks(m), (std::vector<bool>{true, false, false}));
}

}  // namespace
}  // namespace invd
