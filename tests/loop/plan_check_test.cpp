// The loop's plan check and its braking fallback, on hand-made plans and a hand-made lane.
#include "sim/loop/plan_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace invd {
namespace {

Plan straightPlan(double speed, int points = 6, double dt = 0.5) {
  Plan p;
  p.dt = dt;
  Trajectory t;
  for (int k = 1; k <= points; ++k) t.points.emplace_back(speed * dt * k, 0.0);
  p.modes.push_back(t);
  return p;
}

TEST(PlanCheck, AcceptsAPlausiblePlan) { EXPECT_EQ(planFault(straightPlan(10)), ""); }

TEST(PlanCheck, RefusesEachKindOfBadPlan) {
  Plan nan = straightPlan(10);
  nan.modes[0].points[3].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(planFault(nan).find("not finite"), std::string::npos);
  Plan inf = straightPlan(10);
  inf.modes[0].points[0].x() = std::numeric_limits<double>::infinity();
  EXPECT_NE(planFault(inf).find("not finite"), std::string::npos);
  EXPECT_NE(planFault(straightPlan(10, 1)).find("at least 2"), std::string::npos);
  EXPECT_NE(planFault(straightPlan(10, 6, 0)).find("increase"), std::string::npos);
  EXPECT_NE(planFault(straightPlan(10, 6, -0.5)).find("increase"), std::string::npos);
  EXPECT_NE(planFault(straightPlan(61)).find("m/s"), std::string::npos);
  EXPECT_EQ(planFault(straightPlan(59)), "");
  Plan far = straightPlan(10);
  far.modes[0].points[5] = {150, 150};
  EXPECT_FALSE(planFault(far).empty());
  Plan none;
  EXPECT_NE(planFault(none).find("no mode"), std::string::npos);
  Plan chosen = straightPlan(10);
  chosen.chosen = 3;
  EXPECT_NE(planFault(chosen).find("chosen"), std::string::npos);
}

TEST(PlanCheck, BrakePlanStopsAlongTheLane) {
  // A lane that runs east, then bends north; the ego is on it at s = 10 heading east at 10 m/s.
  RoutePath lane;
  lane.points = {{0, 0}, {20, 0}, {20, 100}};
  lane.s = {0, 20, 120};
  Scene scene;
  scene.route = &lane;
  scene.route_progress = 10;
  scene.ego.pose = {10, 0, 0};
  scene.ego.speed = 10;
  const Plan p = brakePlan(scene, 4.0);
  EXPECT_EQ(planFault(p), "");
  const auto& pts = p.best().points;
  ASSERT_EQ(pts.size(), 6u);
  // It stops after v^2 / 2a = 12.5 m: 10 m to the bend, then 2.5 m north (left in the ego frame).
  EXPECT_NEAR(pts.back().x(), 10.0, 1e-9);
  EXPECT_NEAR(pts.back().y(), 2.5, 1e-9);
  EXPECT_NEAR(pts[0].x(), 4.5, 1e-9);  // 10 * 0.5 - 0.5 * 4 * 0.25
  // Far off its lane it brakes straight ahead.
  scene.ego.pose = {10, 8, 0};
  const Plan off = brakePlan(scene, 4.0);
  EXPECT_NEAR(off.best().points.back().x(), 12.5, 1e-9);
  EXPECT_NEAR(off.best().points.back().y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace invd
