#include "sim/metrics/scenario_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/metrics/motion_profile.h"
#include "tests/metrics/run_builders.h"

namespace invd {
namespace {

using testing::brakeRun;
using testing::makeRun;
using testing::straightRun;

CollisionEvent hit(AgentClass cls, bool at_fault) {
  CollisionEvent c;
  c.agent_class = cls;
  c.at_fault = at_fault;
  return c;
}

TEST(ScenarioMetrics, StraightConstantSpeedRunIsPerfect) {
  // 100 ticks at 10 m/s: 99 m driven, route completed, no events.
  const ScenarioMetrics m = computeMetrics(straightRun());
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.off_road, 0);
  EXPECT_EQ(m.red_light, 0);
  EXPECT_DOUBLE_EQ(m.comfort, 1.0);
  EXPECT_DOUBLE_EQ(m.oscillation, 0.0);
  EXPECT_DOUBLE_EQ(m.route_completion, 1.0);
  EXPECT_TRUE(std::isnan(m.progress_ratio));  // no expert progress given
  EXPECT_NEAR(m.progress_m, 99.0, 1e-9);
  EXPECT_NEAR(m.distance_m, 99.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.min_ttc, kTtcHorizon);  // every tick infinite -> capped at 3 s
  EXPECT_DOUBLE_EQ(m.speed_compliance, 1.0);
  EXPECT_DOUBLE_EQ(m.driving_score, 1.0);
  EXPECT_DOUBLE_EQ(m.cls, 1.0);
  EXPECT_EQ(m.success, 1);
  EXPECT_TRUE(std::isnan(m.planner_ms_mean));
}

TEST(ScenarioMetrics, HardBrakeIsUncomfortable) {
  // 10 m/s, brake at -6 m/s^2 from t = 2 s to a stop at t = 3.67 s; 50 ticks.
  const RunRecord run = brakeRun(50, 10.0, 6.0, 2.0);
  const MotionProfile p = motionProfile(run.ticks, run.dt);
  EXPECT_NEAR(p.lon_accel[28], -6.0, 1e-9);  // inside the linear part of the brake
  const ScenarioMetrics m = computeMetrics(run);
  // The ~17 braking ticks and the jerk around the two kinks fail; cruise and standstill pass.
  EXPECT_LT(m.comfort, 0.7);
  EXPECT_GT(m.comfort, 0.3);
  // comfortable = 0 removes the comfort weight: cls = (5 + 5 + 4) / 16.
  EXPECT_NEAR(m.cls, 14.0 / 16.0, 1e-12);
}

TEST(ScenarioMetrics, GentleBrakeIsComfortable) {
  const ScenarioMetrics m = computeMetrics(brakeRun(150, 10.0, 1.5, 2.0));
  EXPECT_DOUBLE_EQ(m.comfort, 1.0);
}

TEST(ScenarioMetrics, YawRateAndLateralAccelBounds) {
  // 2 m/s at 1.2 rad/s: |yaw rate| > 0.95 on every tick (a_lat = 2.4 is fine).
  EXPECT_DOUBLE_EQ(computeMetrics(makeRun(
                                      50, [](double) { return 2.0; }, [](double) { return 1.2; }))
                       .comfort,
                   0.0);
  // 10 m/s at 0.6 rad/s: a_lat = 6 > 4.89 on every tick; at 0.3 rad/s a_lat = 3 passes.
  EXPECT_DOUBLE_EQ(computeMetrics(makeRun(
                                      50, [](double) { return 10.0; }, [](double) { return 0.6; }))
                       .comfort,
                   0.0);
  EXPECT_DOUBLE_EQ(computeMetrics(makeRun(
                                      50, [](double) { return 10.0; }, [](double) { return 0.3; }))
                       .comfort,
                   1.0);
}

TEST(ScenarioMetrics, ZigZagOscillates) {
  // 10 m/s, yaw rate +-0.1 rad/s switching every second (a_lat = +-1 m/s^2) for 10 s:
  // 10 half-waves, 9 sign changes in 10 s driven.
  auto zigzag = [](double amp) {
    return [amp](double t) { return (static_cast<int>(std::floor(t + 1e-9)) % 2 ? -amp : amp); };
  };
  const ScenarioMetrics m = computeMetrics(makeRun(
      100, [](double) { return 10.0; }, zigzag(0.1)));
  EXPECT_DOUBLE_EQ(m.oscillation, 9.0);
  // The same wobble at +-0.3 m/s^2 stays under the 0.5 m/s^2 threshold.
  EXPECT_DOUBLE_EQ(computeMetrics(makeRun(
                                      100, [](double) { return 10.0; }, zigzag(0.03)))
                       .oscillation,
                   0.0);
}

TEST(ScenarioMetrics, CollisionsByClassAndFault) {
  RunRecord run = straightRun();
  run.ticks[10].new_collisions = {hit(AgentClass::car, true), hit(AgentClass::pedestrian, false)};
  run.ticks[20].new_collisions = {hit(AgentClass::bicycle, true)};
  run.ticks[30].new_collisions = {hit(AgentClass::truck, false)};
  const ScenarioMetrics m = computeMetrics(run);
  EXPECT_EQ(m.collisions, 4);
  EXPECT_EQ(m.collisions_vehicle, 2);
  EXPECT_EQ(m.collisions_pedestrian, 2);
  EXPECT_EQ(m.at_fault_collisions, 2);
  EXPECT_EQ(m.success, 0);
  EXPECT_NEAR(m.driving_score, 0.6 * 0.6 * 0.5 * 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(m.cls, 0.0);
}

TEST(ScenarioMetrics, PenaltiesMultiply) {
  RunRecord run = straightRun();
  run.ticks[10].new_collisions = {hit(AgentClass::car, false)};
  run.ticks[50].red_light_crossed = true;
  EXPECT_NEAR(computeMetrics(run).driving_score, 0.6 * 0.7 * 1.0, 1e-12);
  // Half the route and not completed: RC 0.5 and the timeout penalty.
  for (auto& t : run.ticks) t.route_progress *= 0.5;
  run.route_completed = false;
  const ScenarioMetrics m = computeMetrics(run);
  EXPECT_NEAR(m.route_completion, 0.5, 1e-12);
  EXPECT_NEAR(m.driving_score, 0.5 * 0.6 * 0.7 * 0.7, 1e-12);
  EXPECT_EQ(m.red_light, 1);
  EXPECT_EQ(m.success, 0);
}

TEST(ScenarioMetrics, OffRoadEventsAndFraction) {
  RunRecord run = straightRun(10);
  const bool pattern[10] = {false, true, true, false, true, false, false, false, false, false};
  for (int i = 0; i < 10; ++i) run.ticks[i].off_road = pattern[i];
  const ScenarioMetrics m = computeMetrics(run);
  EXPECT_EQ(m.off_road, 1);
  EXPECT_EQ(m.off_road_events, 2);
  EXPECT_DOUBLE_EQ(m.off_road_fraction, 0.3);
  EXPECT_NEAR(m.driving_score, 0.65 * 0.65, 1e-12);
  EXPECT_DOUBLE_EQ(m.cls, 0.0);  // drivable-area compliance multiplier
  EXPECT_EQ(m.success, 0);
}

TEST(ScenarioMetrics, RouteCompletionFromTheStartPoint) {
  // Starts 10 m along a 110 m route and reaches 60 m: 50 of the 100 m to go.
  RunRecord run = straightRun(51, 10.0);  // progress 0..50 m
  for (auto& t : run.ticks) t.route_progress += 10.0;
  run.route_length = 110.0;
  run.route_completed = false;
  EXPECT_NEAR(computeMetrics(run).route_completion, 0.5, 1e-12);
  run.route_length = 40.0;  // overshoot clips to 1
  EXPECT_DOUBLE_EQ(computeMetrics(run).route_completion, 1.0);
}

TEST(ScenarioMetrics, ProgressRatioClipsAndThresholds) {
  RunRecord run = straightRun(51, 10.0);  // ego progress 50 m
  run.expert_progress = 100.0;
  EXPECT_NEAR(computeMetrics(run).progress_ratio, 0.5, 1e-12);
  run.expert_progress = 40.0;
  EXPECT_DOUBLE_EQ(computeMetrics(run).progress_ratio, 1.0);  // clipped
  run.expert_progress = 0.0;
  EXPECT_DOUBLE_EQ(computeMetrics(run).progress_ratio, 1.0);  // expert did not move
  run.expert_progress = -1.0;
  EXPECT_TRUE(std::isnan(computeMetrics(run).progress_ratio));
  // Ego barely moves (1 m < 2 m threshold): 2 / 100.
  RunRecord slow = straightRun(11, 1.0);
  slow.expert_progress = 100.0;
  slow.route_completed = false;
  slow.route_length = 100.0;
  const ScenarioMetrics m = computeMetrics(slow);
  EXPECT_NEAR(m.progress_ratio, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(m.cls, 0.0);  // not making progress (0.02 < 0.2)
}

TEST(ScenarioMetrics, ClsProgressTermUsesProgressRatio) {
  RunRecord run = straightRun(51, 10.0);
  run.expert_progress = 100.0;  // ratio 0.5, route completed
  EXPECT_NEAR(computeMetrics(run).cls, (5 * 0.5 + 5 + 4 + 2) / 16.0, 1e-12);
}

TEST(ScenarioMetrics, MinTtcCappedAndBound) {
  RunRecord run = straightRun();
  run.ticks[5].ttc = 4.0;
  EXPECT_DOUBLE_EQ(computeMetrics(run).min_ttc, 3.0);
  run.ticks[6].ttc = 2.0;
  run.ticks[7].ttc = 0.96;
  ScenarioMetrics m = computeMetrics(run);
  EXPECT_DOUBLE_EQ(m.min_ttc, 0.96);
  EXPECT_DOUBLE_EQ(m.cls, 1.0);  // 0.96 >= 0.95
  run.ticks[8].ttc = 0.8;
  m = computeMetrics(run);
  EXPECT_DOUBLE_EQ(m.min_ttc, 0.8);
  EXPECT_NEAR(m.cls, (5 + 0 + 4 + 2) / 16.0, 1e-12);
}

TEST(ScenarioMetrics, OverspeedLowersSpeedCompliance) {
  // 12 m/s under a 10 m/s limit for 10 s: 20 m of overspeed over 2.23 m/s * 10 s.
  RunRecord run = straightRun(100, 12.0);
  for (auto& t : run.ticks) t.speed_limit = 10.0;
  const ScenarioMetrics m = computeMetrics(run);
  const double expected = 1.0 - 20.0 / 22.3;
  EXPECT_NEAR(m.speed_compliance, expected, 1e-12);
  EXPECT_NEAR(m.cls, (5 + 5 + 4 * expected + 2) / 16.0, 1e-12);
  for (auto& t : run.ticks) t.speed_limit = 5.0;  // 7 m/s over: clipped at 0
  EXPECT_DOUBLE_EQ(computeMetrics(run).speed_compliance, 0.0);
}

TEST(ScenarioMetrics, AtFaultChangesClsMultiplier) {
  RunRecord run = straightRun();
  run.ticks[40].new_collisions = {hit(AgentClass::car, false)};
  EXPECT_DOUBLE_EQ(computeMetrics(run).cls, 0.5);
  run.ticks[40].new_collisions[0].at_fault = true;
  EXPECT_DOUBLE_EQ(computeMetrics(run).cls, 0.0);
}

TEST(ScenarioMetrics, PlannerTiming) {
  RunRecord run = straightRun(10);
  for (int i = 1; i <= 20; ++i) run.planner_ms.push_back(21 - i);  // 20..1, unsorted
  const ScenarioMetrics m = computeMetrics(run);
  EXPECT_DOUBLE_EQ(m.planner_ms_mean, 10.5);
  EXPECT_NEAR(m.planner_ms_p95, 19.05, 1e-12);  // position 0.95 * 19 = 18.05
}

TEST(ScenarioMetrics, EmptyRunIsZero) {
  RunRecord run;
  run.route_length = 100;
  const ScenarioMetrics m = computeMetrics(run);
  EXPECT_DOUBLE_EQ(m.route_completion, 0.0);
  EXPECT_DOUBLE_EQ(m.driving_score, 0.0);
  EXPECT_DOUBLE_EQ(m.cls, 0.0);
  EXPECT_EQ(m.success, 0);
}

}  // namespace
}  // namespace invd
