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
  // No multiplier: the 3 m driven off road (of 9) are left out of route completion.
  EXPECT_NEAR(m.route_completion, 6.0 / 9.0, 1e-12);
  EXPECT_NEAR(m.driving_score, 6.0 / 9.0, 1e-12);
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

TEST(ScenarioMetrics, ProgressOutsideTheCorridorIsNotCreditedNorEarnedTwice) {
  RunRecord run = straightRun(100, 10.0);  // 1 m per tick, 99 m
  run.route_completed = false;
  run.route_length = 99.0;
  for (int i = 30; i < 60; ++i) run.ticks[i].in_corridor = false;
  EXPECT_NEAR(computeMetrics(run).route_completion, 69.0 / 99.0, 1e-12);
  EXPECT_NEAR(computeMetrics(run).progress_m, 69.0, 1e-12);
  // Back 10 m and forward again inside the corridor: the same metres are not paid twice.
  RunRecord back = straightRun(60, 10.0);
  back.route_completed = false;
  back.route_length = 100.0;
  for (int i = 40; i < 50; ++i) back.ticks[i].route_progress = 39.0 - (i - 39);
  for (int i = 50; i < 60; ++i) back.ticks[i].route_progress = 29.0 + 2 * (i - 49);
  EXPECT_NEAR(computeMetrics(back).progress_m, 49.0, 1e-12);  // up to 39, then 39 -> 49
}

TEST(ScenarioMetrics, CompletedRouteCreditsItsLastMetresOnlyWhenOnRoute) {
  RunRecord run = straightRun(50, 10.0);  // 49 m of a 50 m route: the last step ends it
  run.route_length = 50.0;
  EXPECT_DOUBLE_EQ(computeMetrics(run).route_completion, 1.0);
  run.ticks.back().in_corridor = false;
  EXPECT_NEAR(computeMetrics(run).route_completion, 48.0 / 50.0, 1e-12);
}

TEST(ScenarioMetrics, WrongWayCountsDistanceAndTheDirectionMultiplier) {
  RunRecord run = straightRun(100, 10.0);
  for (int i = 20; i < 25; ++i) run.ticks[i].wrong_way = true;  // 5 m within 1 s
  ScenarioMetrics m = computeMetrics(run);
  EXPECT_EQ(m.wrong_way, 1);
  EXPECT_NEAR(m.wrong_way_m, 5.0, 1e-9);
  EXPECT_NEAR(m.wrong_way_1s_max_m, 5.0, 1e-9);
  EXPECT_NEAR(m.route_completion, 94.0 / 99.0, 1e-12);
  EXPECT_EQ(m.success, 0);
  const double weighted = (5 * m.route_completion + 5 + 4 + 2) / 16.0;
  EXPECT_NEAR(m.cls, 0.5 * weighted, 1e-12);                    // 2 m <= 5 m < 6 m
  for (int i = 60; i < 61; ++i) run.ticks[i].wrong_way = true;  // a second, short entry
  m = computeMetrics(run);
  EXPECT_EQ(m.wrong_way, 2);
  for (int i = 20; i < 40; ++i) run.ticks[i].wrong_way = true;  // 10 m in a 1 s window
  m = computeMetrics(run);
  EXPECT_NEAR(m.wrong_way_1s_max_m, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.cls, 0.0);
  RunRecord brief = straightRun(100, 10.0);
  brief.ticks[50].wrong_way = true;  // 1 m: under 2 m, no multiplier
  EXPECT_NEAR(computeMetrics(brief).cls, (5 * (98.0 / 99.0) + 11) / 16.0, 1e-12);
}

TEST(ScenarioMetrics, SkippedEventsAreCounted) {
  RunRecord run = straightRun(10);
  run.events = {EventOutcome{0, "brake", 1.0, true, 1.0, "lead", ""},
                EventOutcome{1, "cut_in", 2.0, false, 2.0, "", "no such car"}};
  EXPECT_EQ(computeMetrics(run).events_skipped, 1);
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
