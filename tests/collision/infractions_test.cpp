#include "sim/collision/infractions.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scene.h"

namespace invd {
namespace {

using testing_scene::car;
using testing_scene::egoScene;

DrivableArea twoLaneRoad() {
  DrivableArea a;
  a.lanes = {{{-500, 0}, {500, 0}, {500, 3.5}, {-500, 3.5}},
             {{-500, 3.5}, {500, 3.5}, {500, 7}, {-500, 7}}};
  return a;
}

// A two-way road: lane 0 eastbound (y in [0, 3.5]), lane 1 westbound (y in [3.5, 7]), and a
// junction square east of x = 500.
DrivableArea twoWayRoad() {
  DrivableArea a = twoLaneRoad();
  a.lane_centres = {{{-500, 1.75}, {500, 1.75}}, {{500, 5.25}, {-500, 5.25}}};
  a.junctions = {{{500, 0}, {520, 0}, {520, 7}, {500, 7}}};
  return a;
}

TEST(InfractionChecker, WrongWayIsAgainstEveryLaneUnderTheCentre) {
  const InfractionChecker c(twoWayRoad());
  EXPECT_FALSE(c.wrongWay({0, 1.75, 0}));    // own lane
  EXPECT_TRUE(c.wrongWay({0, 5.25, 0}));     // the oncoming lane
  EXPECT_TRUE(c.wrongWay({0, 5.25, 1.4}));   // 100 deg off its direction (west)
  EXPECT_FALSE(c.wrongWay({0, 5.25, 1.7}));  // 83 deg off it
  EXPECT_FALSE(c.wrongWay({0, 5.25, kPi}));  // driving it westbound is fine
  EXPECT_FALSE(c.wrongWay({0, 3.5, 0}));     // on the line: one lane agrees
  EXPECT_FALSE(c.wrongWay({510, 5.25, 0}));  // junctions have no direction
  EXPECT_FALSE(c.wrongWay({0, 20, 0}));      // off every lane: off road, not wrong way
  EXPECT_FALSE(InfractionChecker(twoLaneRoad()).wrongWay({0, 5.25, 0}));  // no centre lines
  Scene s = egoScene(-1.3, 5.25, 0, 10.0);
  TickRecord rec;
  InfractionChecker(twoWayRoad()).check(s, 0, 1, rec);
  EXPECT_TRUE(rec.wrong_way);
  EXPECT_FALSE(rec.off_road);
}

TEST(InfractionChecker, CorridorIsItsLanesInTheirDirection) {
  const InfractionChecker c(twoWayRoad(), {0}, 1.0);
  EXPECT_TRUE(c.inCorridor({0, 1.75, 0}));
  EXPECT_TRUE(c.inCorridor({0, 4.3, 0.2}));    // 0.8 m over the lane line: within tolerance
  EXPECT_FALSE(c.inCorridor({0, 5.25, 0}));    // in the other lane
  EXPECT_FALSE(c.inCorridor({0, 1.75, kPi}));  // in the lane, against it
  EXPECT_FALSE(c.inCorridor({510, 3, 0}));     // a junction that is not on the route
  EXPECT_TRUE(InfractionChecker(twoWayRoad()).inCorridor({0, 50, 0}));  // no corridor given
}

TEST(InfractionChecker, QuietTick) {
  InfractionChecker checker(twoLaneRoad());
  Scene s = egoScene(0, 1.75, 0, 10.0);
  s.agents = {car("lead", 40, 1.75, 0, 10.0)};
  TickRecord rec;
  checker.check(s, 2.0, 3.0, rec);
  EXPECT_FALSE(rec.off_road);
  EXPECT_FALSE(rec.red_light_crossed);
  EXPECT_TRUE(std::isinf(rec.ttc));
  EXPECT_TRUE(rec.new_collisions.empty());
}

TEST(InfractionChecker, FillsEveryField) {
  InfractionChecker checker(twoLaneRoad());
  Scene s = egoScene(0, -0.5, 0.0, 10.0);  // right corners 1.4 m off the road
  s.stop_lines = {StopLine{3.5, Vec2(3.5, 1.75), LightState::red}};
  s.agents = {car("oncoming", 30, -0.5, kPi, 10.0), car("side", 1.3, 1.2, 0, 10.0, 3.8)};
  TickRecord rec;
  checker.check(s, 3.0, 4.0, rec);
  EXPECT_TRUE(rec.off_road);
  EXPECT_TRUE(rec.red_light_crossed);
  EXPECT_NEAR(rec.ttc, 1.3, 1e-9);  // gap 24.658 m at 20 m/s
  ASSERT_EQ(rec.new_collisions.size(), 1u);
  EXPECT_EQ(rec.new_collisions[0].kind, "active_lateral");
  EXPECT_TRUE(rec.new_collisions[0].at_fault);  // not fully inside one lane
  TickRecord next;
  checker.check(s, 4.0, 5.0, next);
  EXPECT_FALSE(next.red_light_crossed);
  EXPECT_TRUE(next.new_collisions.empty());
}

TEST(InfractionChecker, LateralHitInsideLaneIsNotAtFault) {
  InfractionChecker checker(twoLaneRoad());
  Scene s = egoScene(0, 1.75, 0, 10.0);                      // centred in lane 0
  s.agents = {car("merging", 1.3, 3.45, -0.02, 10.0, 3.8)};  // cutting in from lane 1
  TickRecord rec;
  checker.check(s, 0, 1, rec);
  ASSERT_EQ(rec.new_collisions.size(), 1u);
  EXPECT_EQ(rec.new_collisions[0].kind, "active_lateral");
  EXPECT_FALSE(rec.new_collisions[0].at_fault);
}

}  // namespace
}  // namespace invd
