#include "sim/collision/drivable_area.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sim/world/frames.h"

namespace invd {
namespace {

Polyline rect(double x0, double y0, double x1, double y1, bool clockwise = false) {
  if (clockwise) return {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Two lanes of a straight road, x in [0, 100], y in [0, 3.5] and [3.5, 7], and an L-shaped
// junction at its end: x in [100, 120], y in [0, 7], plus an arm x in [100, 107], y in [7, 30].
DrivableArea road() {
  DrivableArea a;
  a.lanes = {rect(0, 0, 100, 3.5, /*clockwise=*/true), rect(0, 3.5, 100, 7)};
  a.junctions = {{{100, 0}, {120, 0}, {120, 7}, {107, 7}, {107, 30}, {100, 30}, {100, 0}}};
  return a;
}

TEST(DrivableArea, DistanceOutside) {
  const DrivableAreaIndex idx(road());
  EXPECT_EQ(idx.polygonCount(), 3u);
  EXPECT_DOUBLE_EQ(idx.distanceOutside(Vec2(50, 1)), 0);
  EXPECT_DOUBLE_EQ(idx.distanceOutside(Vec2(50, 5)), 0);
  EXPECT_NEAR(idx.distanceOutside(Vec2(50, -2)), 2, 1e-12);
  EXPECT_NEAR(idx.distanceOutside(Vec2(50, 9)), 2, 1e-12);
  EXPECT_DOUBLE_EQ(idx.distanceOutside(Vec2(103, 20)), 0);    // junction arm
  EXPECT_NEAR(idx.distanceOutside(Vec2(115, 20)), 8, 1e-12);  // in the L's notch
  EXPECT_NEAR(idx.distanceOutside(Vec2(-3, -4)), 5, 1e-12);   // off the corner
  EXPECT_EQ(DrivableAreaIndex(DrivableArea{}).distanceOutside(Vec2(0, 0)),
            std::numeric_limits<double>::infinity());
}

TEST(DrivableArea, OffRoadTolerance) {
  const DrivableAreaIndex idx(road());
  const Box2 in_lane{50, 1.75, 0, 4.084, 1.85};
  EXPECT_FALSE(idx.cornersOffRoad(in_lane));
  const Box2 out_02{50, -0.2 + 0.925, 0, 4.084, 1.85};  // right corners 0.2 m below the edge
  EXPECT_FALSE(idx.cornersOffRoad(out_02));
  const Box2 out_1{50, -1.0 + 0.925, 0, 4.084, 1.85};
  EXPECT_TRUE(idx.cornersOffRoad(out_1));
  const Box2 turning{103.5, 15, kPi / 2, 4.084, 1.85};  // in the junction arm
  EXPECT_FALSE(idx.cornersOffRoad(turning));
  const Box2 notch{111, 12, 0.3, 4.084, 1.85};
  EXPECT_TRUE(idx.cornersOffRoad(notch));
  EXPECT_TRUE(DrivableAreaIndex(DrivableArea{}).cornersOffRoad(in_lane));
}

TEST(DrivableArea, LaneContainingBox) {
  const DrivableAreaIndex idx(road());
  EXPECT_EQ(idx.laneContainingBox(Box2{50, 1.75, 0, 4.084, 1.85}), 0);
  EXPECT_EQ(idx.laneContainingBox(Box2{50, 5.25, 0.05, 4.084, 1.85}), 1);
  EXPECT_EQ(idx.laneContainingBox(Box2{50, 3.5, 0, 4.084, 1.85}), -1);   // straddling
  EXPECT_EQ(idx.laneContainingBox(Box2{50, 0.87, 0, 4.084, 1.85}), 0);   // 0.055 m over
  EXPECT_EQ(idx.laneContainingBox(Box2{50, 0.7, 0, 4.084, 1.85}), -1);   // 0.225 m over
  EXPECT_EQ(idx.laneContainingBox(Box2{110, 3.5, 0, 4.084, 1.85}), -1);  // junction only
  EXPECT_EQ(idx.laneContainingBox(Box2{99, 1.75, 0, 4.084, 1.85}), -1);  // lane into junction
  EXPECT_EQ(idx.laneContainingBox(Box2{50, 1.75, 0, 0.1, 0.1}), 0);      // tiny box
}

// A grid network of thousands of rotated, non-convex lane shapes: the index answers as brute
// force does (its speed: `invdrive bench sim`).
TEST(DrivableArea, ManyLanesMatchBruteForce) {
  DrivableArea area;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) {
      const Pose2 p{i * 40.0, j * 40.0, 0.1 * ((i * 7 + j * 3) % 10)};
      Polyline lane;
      for (const Vec2& v : {Vec2(0, 0), Vec2(30, 0), Vec2(30, 3.5), Vec2(15, 2.5), Vec2(0, 3.5)})
        lane.push_back(egoToWorld(p, v));
      area.lanes.push_back(lane);
    }
  const DrivableAreaIndex idx(area);
  ASSERT_EQ(idx.polygonCount(), 3600u);

  std::vector<DrivableAreaIndex> singles;
  for (const Polyline& lane : area.lanes) {
    DrivableArea one;
    one.lanes = {lane};
    singles.emplace_back(one);
  }
  auto brute = [&](const Vec2& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const DrivableAreaIndex& one : singles) best = std::min(best, one.distanceOutside(p));
    return best;
  };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-50, 2450);
  for (int k = 0; k < 100; ++k) {
    const Vec2 p(u(rng), u(rng));
    EXPECT_NEAR(idx.distanceOutside(p), brute(p), 1e-9);
  }

  std::vector<Box2> boxes;
  for (int k = 0; k < 2000; ++k) boxes.push_back(Box2{u(rng), u(rng), u(rng), 4.084, 1.85});
  int off = 0, in_lane = 0;
  for (const Box2& b : boxes) {
    off += idx.cornersOffRoad(b);
    in_lane += idx.laneContainingBox(b) >= 0;
  }
  EXPECT_GT(off, 0);
  EXPECT_GT(in_lane, 0);
}

}  // namespace
}  // namespace invd
