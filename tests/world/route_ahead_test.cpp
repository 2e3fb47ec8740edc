// The route ahead: six points 5 m apart along the route path from the ego's progress, in the ego
// frame, clamped at the path's end.
#include "sim/world/route_ahead.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/polyline.h"

namespace invd {
namespace {

// 20 m east, then 20 m north: a left turn at (20, 0).
RoutePath leftTurn() {
  RoutePath path;
  path.points = {{0, 0}, {20, 0}, {20, 20}};
  path.s = arcLengths(path.points);
  return path;
}

TEST(RouteAhead, FollowsTheTurnInTheEgoFrame) {
  const RoutePath path = leftTurn();
  Scene scene;
  scene.route = &path;
  scene.route_progress = 10;
  scene.ego.pose = {10, 0, 0};
  const std::vector<Vec2> want{{5, 0}, {10, 0}, {10, 5}, {10, 10}, {10, 15}, {10, 20}};
  auto got = routeAhead(scene);
  ASSERT_EQ(got.size(), size_t(kRouteAheadPoints));
  for (size_t k = 0; k < want.size(); ++k) EXPECT_LT((got[k] - want[k]).norm(), 1e-9) << k;
  // The ego turned a quarter to the left: what was ahead is now to its right.
  scene.ego.pose.yaw = M_PI / 2;
  got = routeAhead(scene);
  for (size_t k = 0; k < want.size(); ++k)
    EXPECT_LT((got[k] - Vec2(want[k].y(), -want[k].x())).norm(), 1e-9) << k;
}

TEST(RouteAhead, StopsAtThePathsEndAndIsEmptyWithoutARoute) {
  const RoutePath path = leftTurn();
  Scene scene;
  scene.route_progress = 30;
  scene.ego.pose = {20, 10, M_PI / 2};
  EXPECT_TRUE(routeAhead(scene).empty());
  scene.route = &path;
  const auto got = routeAhead(scene);
  ASSERT_EQ(got.size(), size_t(kRouteAheadPoints));
  EXPECT_LT((got[0] - Vec2(5, 0)).norm(), 1e-9);
  for (size_t k = 1; k < got.size(); ++k) EXPECT_LT((got[k] - Vec2(10, 0)).norm(), 1e-9) << k;
}

}  // namespace
}  // namespace invd
