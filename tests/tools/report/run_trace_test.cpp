// The per-run trace of the HTML report: columns, finite-difference acceleration, infraction
// markers at their onsets, and the JSON round trip.
#include "tools/report/run_trace.h"

#include <gtest/gtest.h>

namespace invd {
namespace {

RunRecord straightRun(int n) {
  RunRecord rec;
  for (int i = 0; i < n; ++i) {
    TickRecord t;
    t.time = 0.1 * (i + 1);
    t.ego_pose = {1.0 * i, 2.0, 0.0};
    t.speed = 0.5 * i;
    t.speed_limit = 13.9;
    rec.ticks.push_back(t);
  }
  return rec;
}

TEST(RunTrace, ColumnsAndAcceleration) {
  const RunTrace tr = traceOf(straightRun(4));
  ASSERT_EQ(tr.t.size(), 4u);
  EXPECT_DOUBLE_EQ(tr.x[3], 3.0);
  EXPECT_DOUBLE_EQ(tr.y[3], 2.0);
  EXPECT_DOUBLE_EQ(tr.speed[2], 1.0);
  EXPECT_DOUBLE_EQ(tr.speed_limit[0], 13.9);
  EXPECT_DOUBLE_EQ(tr.accel[0], 0.0);  // no earlier tick
  EXPECT_NEAR(tr.accel[1], 5.0, 1e-9);
  EXPECT_TRUE(tr.markers.empty());
}

TEST(RunTrace, MarkersAtOnsets) {
  RunRecord rec = straightRun(8);
  rec.ticks[1].off_road = rec.ticks[2].off_road = true;  // one stretch: one marker
  rec.ticks[5].off_road = true;                          // a second one
  rec.ticks[2].wrong_way = true;
  rec.ticks[3].red_light_crossed = true;
  CollisionEvent c;
  c.agent_id = "lead";
  c.at_fault = false;
  rec.ticks[4].new_collisions.push_back(c);
  const RunTrace tr = traceOf(rec);
  ASSERT_EQ(tr.markers.size(), 5u);
  EXPECT_EQ(tr.markers[0].type, "off_road");
  EXPECT_DOUBLE_EQ(tr.markers[0].x, 1.0);
  EXPECT_EQ(tr.markers[1].type, "wrong_way");
  EXPECT_EQ(tr.markers[2].type, "red_light");
  EXPECT_EQ(tr.markers[3].type, "collision");
  EXPECT_EQ(tr.markers[3].detail, "lead (car, not at fault)");
  EXPECT_EQ(tr.markers[4].type, "off_road");
  EXPECT_DOUBLE_EQ(tr.markers[4].x, 5.0);
}

TEST(RunTrace, RouteDeviationWhereTheEgoLeftForGood) {
  RunRecord rec = straightRun(10);
  rec.ticks[2].in_corridor = false;  // came back: not the deviation
  for (int i = 6; i < 10; ++i) rec.ticks[i].in_corridor = false;
  rec.ticks[8].red_light_crossed = true;
  rec.ended_by = "route_deviation";
  const RunTrace tr = traceOf(rec);
  ASSERT_EQ(tr.markers.size(), 2u);
  EXPECT_EQ(tr.markers[0].type, "route_deviation");
  EXPECT_DOUBLE_EQ(tr.markers[0].x, 6.0);
  EXPECT_EQ(tr.markers[1].type, "red_light");
  rec.ended_by = "duration";
  EXPECT_EQ(traceOf(rec).markers.size(), 1u);  // no deviation marker without the ending
}

TEST(RunTrace, JsonRoundTripIsRoundedAndDeterministic) {
  RunRecord rec = straightRun(3);
  rec.ticks[1].ego_pose.x = 1.23456789;
  rec.ticks[2].new_collisions.push_back({});
  rec.ended_by = "collision";
  const nlohmann::json j = traceJson(traceOf(rec));
  EXPECT_EQ(j.dump(), traceJson(traceOf(rec)).dump());
  const RunTrace back = traceFromJson(j);
  EXPECT_DOUBLE_EQ(back.x[1], 1.235);
  EXPECT_EQ(back.ended_by, "collision");
  ASSERT_EQ(back.markers.size(), 1u);
  EXPECT_EQ(back.markers[0].type, "collision");
  nlohmann::json bad = j;
  bad["speed"].push_back(1.0);
  EXPECT_THROW(traceFromJson(bad), std::runtime_error);
  EXPECT_THROW(traceFromJson(nlohmann::json::object()), std::runtime_error);
}

TEST(RunTrace, Paths) {
  EXPECT_EQ(tracePath("out", "a__s0"), "out/traces/a__s0.json");
  EXPECT_EQ(thumbnailPath("out", "a__s0"), "out/report_files/a__s0.bev.png");
}

}  // namespace
}  // namespace invd
