#include "sim/traffic/route_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"
#include "tests/traffic/maps.h"

namespace invd {
namespace {

// Largest gap between consecutive points up to arc length `until`.
double maxGap(const RoutePath& p, double until) {
  double gap = 0;
  for (size_t i = 1; i < p.points.size() && p.s[i] <= until; ++i)
    gap = std::max(gap, (p.points[i] - p.points[i - 1]).norm());
  return gap;
}

// Largest heading change between consecutive segments (a jump shows as a sharp kink), rad.
double maxKink(const RoutePath& p) {
  double kink = 0;
  for (size_t i = 2; i < p.points.size(); ++i) {
    const Vec2 a = p.points[i - 1] - p.points[i - 2], b = p.points[i] - p.points[i - 1];
    kink = std::max(kink, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
  }
  return kink;
}

TEST(RoutePath, StraightRouteIsContinuousAndEndsAtTheLastEdge) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  const LaidOutRoute r = layOutRoute(net, {"eb0", "eb1", "eb2"}, 0);
  EXPECT_LT(maxKink(r.path), 0.5);
  const double edges =
      net.edge("eb0")->length() + net.edge("eb1")->length() + net.edge("eb2")->length();
  EXPECT_GT(r.path.length(), edges);  // plus the junction passages
  EXPECT_LT(r.path.length(), edges + 80);
  EXPECT_EQ(r.junction_spans.size(), 2u);
  EXPECT_FALSE(r.signals.empty());  // the arterial is signalised
  EXPECT_EQ(commandAt(r.path, 0, 1e9), Command::straight);
  EXPECT_EQ(r.path.points.size(), r.path.speed_limit.size());
  // The path lies on the road: every 2 m of it outside the junctions is within half a lane of a
  // lane centre of the route's edges.
  size_t checked = 0;
  for (double at = 0; at < r.path.length(); at += 2.0) {
    bool in_junction = false;
    for (const auto& [s0, s1] : r.junction_spans)
      in_junction = in_junction || (at >= s0 - 1 && at <= s1 + 1);
    if (in_junction) continue;
    const Vec2 p = pointAt(r.path.points, r.path.s, at);
    double nearest = 1e9, half_width = 0;
    for (const char* id : {"eb0", "eb1", "eb2"})
      for (const NetLane& lane : net.edge(id)->lanes) {
        const auto s = arcLengths(lane.shape);
        const double d = (pointAt(lane.shape, s, project(lane.shape, s, p).s) - p).norm();
        if (d < nearest) nearest = d, half_width = lane.width / 2;
      }
    EXPECT_LT(nearest, half_width) << "at s " << at;
    ++checked;
  }
  EXPECT_GT(double(checked), 0.4 * edges);  // most of the route is on its edges
}

TEST(RoutePath, TurnsGiveTheirCommandNearTheJunctionOnly) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  const LaidOutRoute r = layOutRoute(net, {"eb1", "s2_out"}, 0);
  ASSERT_EQ(r.junction_spans.size(), 1u);
  const double junction = r.junction_spans[0].first;
  EXPECT_EQ(commandAt(r.path, junction - 10, 20), Command::right);
  EXPECT_EQ(commandAt(r.path, 0, 20), Command::straight);
  // The path turns right: the heading after the junction is about -90 degrees from before.
  const double h0 = headingAt(r.path.points, r.path.s, 1.0);
  const double h1 = headingAt(r.path.points, r.path.s, r.path.length() - 1.0);
  double d = h1 - h0;
  while (d > 3.14159) d -= 2 * 3.14159265;
  while (d < -3.14159) d += 2 * 3.14159265;
  EXPECT_NEAR(d, -3.14159265 / 2, 0.3);
}

TEST(RoutePath, LaneChangeIsBlendedNotJumped) {
  // From the right lane to a left turn: the path must move over a lane before the junction.
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  const LaidOutRoute r = layOutRoute(net, {"eb1", "n2_out"}, 0);
  // The blend is sampled every ~2 m along the first edge, and nowhere kinks.
  EXPECT_LT(maxGap(r.path, net.edge("eb1")->length()), 3.0);
  EXPECT_LT(maxKink(r.path), 0.6);
  EXPECT_EQ(commandAt(r.path, r.junction_spans[0].first - 5, 20), Command::left);
}

TEST(RoutePath, TrimCutsAtTheGivenArcLength) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  LaidOutRoute r = layOutRoute(net, {"eb1"}, 0);
  trimPath(r.path, 50.0);
  EXPECT_NEAR(r.path.length(), 50.0, 1e-6);
  EXPECT_EQ(r.path.points.size(), r.path.speed_limit.size());
}

TEST(RoutePath, TargetPointLiesAlongTheRouteAndIsSeenInTheEgoFrame) {
  // A hand-made L: 40 m east, then 40 m north.
  RoutePath p;
  p.points = {{0, 0}, {40, 0}, {40, 40}};
  p.s = {0, 40, 80};
  EXPECT_TRUE(targetPointAt(p, 0).isApprox(Vec2(30, 0)));
  EXPECT_TRUE(targetPointAt(p, 20).isApprox(Vec2(40, 10)));  // round the corner
  EXPECT_TRUE(targetPointAt(p, 70).isApprox(Vec2(40, 40)));  // clamped at the end
  EXPECT_TRUE(targetPointAt(p, -50).isApprox(Vec2(0, 0)));   // clamped at the start
  // An ego at (20, 0) heading east: 30 m ahead is 20 m forward and 10 m to the left.
  const Pose2 ego{20, 0, 0};
  EXPECT_TRUE(worldToEgo(ego, targetPointAt(p, 20)).isApprox(Vec2(20, 10)));
  // The same ego turned to face north: the point is 20 m to its right and 10 m ahead.
  const Pose2 north{20, 0, M_PI / 2};
  EXPECT_TRUE(worldToEgo(north, targetPointAt(p, 20)).isApprox(Vec2(10, -20), 1e-9));
}

TEST(RoutePath, UnconnectedEdgesAreAnError) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  EXPECT_THROW(layOutRoute(net, {"eb1", "eb3"}, 0), std::runtime_error);
  EXPECT_THROW(layOutRoute(net, {"nope"}, 0), std::runtime_error);
}

}  // namespace
}  // namespace invd
