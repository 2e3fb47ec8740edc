#include "sim/collision/collision_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_scene.h"

namespace invd {
namespace {

using testing_scene::car;
using testing_scene::egoScene;

// Reference separating-axis test for two oriented rectangles.
bool satOverlap(const Box2& a, const Box2& b) {
  const std::vector<Vec2> ca = a.corners(), cb = b.corners();
  for (const Box2* box : {&a, &b}) {
    for (double yaw : {box->yaw, box->yaw + kPi / 2}) {
      const Vec2 axis(std::cos(yaw), std::sin(yaw));
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const Vec2& c : ca)
        amin = std::min(amin, c.dot(axis)), amax = std::max(amax, c.dot(axis));
      for (const Vec2& c : cb)
        bmin = std::min(bmin, c.dot(axis)), bmax = std::max(bmax, c.dot(axis));
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

TEST(BoxOverlap, OverlappingAndSeparatedRotatedBoxes) {
  const Box2 a{0, 0, 0.3, 4, 2};
  EXPECT_TRUE(boxesOverlap(a, Box2{3.0, 1.0, -0.8, 4, 2}));
  EXPECT_FALSE(boxesOverlap(a, Box2{6.0, 3.0, -0.8, 4, 2}));
  EXPECT_TRUE(boxesOverlap(a, Box2{0.5, 0.2, 1.2, 1, 1}));  // one inside the other
  // Far from the origin (network coordinates): same answers.
  EXPECT_TRUE(boxesOverlap(Box2{5000, -3000, 0.3, 4, 2}, Box2{5003.0, -2999.0, -0.8, 4, 2}));
  EXPECT_FALSE(boxesOverlap(Box2{5000, -3000, 0.3, 4, 2}, Box2{5006.0, -2997.0, -0.8, 4, 2}));
}

TEST(BoxOverlap, AxisAlignedBoundsOverlapButOrientedBoxesDoNot) {
  const Box2 stick{0, 0, kPi / 4, 6, 0.5};  // thin diagonal from (-2.1,-2.1) to (2.1,2.1)
  const Box2 cube{1.5, -1.5, 0, 1, 1};      // inside the stick's axis-aligned bounds
  EXPECT_FALSE(boxesOverlap(stick, cube));
  EXPECT_FALSE(boxesOverlapFcl(stick, cube));
  EXPECT_TRUE(boxesOverlap(stick, Box2{0.9, 0.9, 0, 1, 1}));
}

TEST(BoxOverlap, FclAgreesWithSeparatingAxes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-5, 5), yaw(-kPi, kPi), side(0.5, 5);
  int disagreements = 0, overlaps = 0;
  for (int i = 0; i < 5000; ++i) {
    const Box2 a{pos(rng), pos(rng), yaw(rng), side(rng), side(rng)};
    const Box2 b{pos(rng), pos(rng), yaw(rng), side(rng), side(rng)};
    const bool sat = satOverlap(a, b);
    overlaps += sat;
    disagreements += sat != boxesOverlap(a, b);
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(overlaps, 500);
}

TEST(BoxOverlap, SegmentAndBehind) {
  const Box2 b{0, 0, 0, 2, 2};
  EXPECT_TRUE(segmentIntersectsBox(Vec2(-3, 0), Vec2(3, 0.5), b));
  EXPECT_TRUE(segmentIntersectsBox(Vec2(0.1, 0.1), Vec2(0.2, 0.2), b));
  EXPECT_FALSE(segmentIntersectsBox(Vec2(-3, 2), Vec2(3, 1.5), b));
  EXPECT_FALSE(segmentIntersectsBox(Vec2(2, -3), Vec2(2, 3), b));
  const Pose2 ego{0, 0, kPi / 2};  // facing north
  EXPECT_TRUE(isBehind(ego, Vec2(0, -5)));
  EXPECT_TRUE(isBehind(ego, Vec2(1, -5)));
  EXPECT_FALSE(isBehind(ego, Vec2(4, -5)));  // 141 deg off the heading: beside, not behind
  EXPECT_FALSE(isBehind(ego, Vec2(0, 5)));
}

// The ego (rear axle at the origin, facing +x) spans x in [-0.742, 3.342], y in +-0.925.
TEST(AtFault, RearEndedByFollowingCarIsNotAtFault) {
  Scene s = egoScene(0, 0, 0, 5.0);
  s.agents = {car("follower", -2.6, 0.1, 0, 9.0)};
  CollisionMonitor m;
  const auto ev = m.update(s, 0);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, "active_rear");
  EXPECT_FALSE(ev[0].at_fault);
  EXPECT_EQ(ev[0].agent_id, "follower");
}

TEST(AtFault, DrivingIntoStoppedCarIsAtFault) {
  Scene s = egoScene(0, 0, 0, 6.0);
  s.time = 4.2;
  s.agents = {car("parked", 5.2, 0.0, 0, 0.0)};
  s.agents[0].cls = AgentClass::truck;
  CollisionMonitor m;
  const auto ev = m.update(s, 0);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, "stopped_track");
  EXPECT_TRUE(ev[0].at_fault);
  EXPECT_DOUBLE_EQ(ev[0].time, 4.2);
  EXPECT_EQ(ev[0].agent_class, AgentClass::truck);
}

TEST(AtFault, StoppedEgoHitIsNotAtFault) {
  Scene s = egoScene(0, 0, 0, 0.0);
  s.agents = {car("crosser", 1.5, 2.5, -kPi / 2, 5.0)};  // coming down onto the ego's side
  CollisionMonitor m;
  const auto ev = m.update(s, -1);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, "stopped_ego");
  EXPECT_FALSE(ev[0].at_fault);
}

TEST(AtFault, FrontIntoMovingCarIsAtFault) {
  Scene s = egoScene(0, 0, 0, 8.0);
  s.agents = {car("crossing", 4.0, 0.0, kPi / 2, 5.0)};  // crossing in front, hit by the bumper
  CollisionMonitor m;
  const auto ev = m.update(s, 0);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, "active_front");
  EXPECT_TRUE(ev[0].at_fault);
}

TEST(AtFault, LateralDependsOnBeingFullyInOneLane) {
  Scene s = egoScene(0, 0, 0, 8.0);
  // Beside the ego, overlapping its left side by 0.15 m, short of its front edge.
  s.agents = {car("side", 1.3, 1.7, 0.0, 8.0, 3.8)};
  const CollisionEvent straddling = classifyCollision(s, s.agents[0], -1);
  EXPECT_EQ(straddling.kind, "active_lateral");
  EXPECT_TRUE(straddling.at_fault);
  const CollisionEvent in_lane = classifyCollision(s, s.agents[0], 3);
  EXPECT_EQ(in_lane.kind, "active_lateral");
  EXPECT_FALSE(in_lane.at_fault);
}

TEST(CollisionMonitor, SameAgentCountedOnce) {
  CollisionMonitor m;
  Scene s = egoScene(0, 0, 0, 3.0);
  s.agents = {car("a", 5.0, 0, 0, 0.0), car("b", 30, 0, 0, 0.0)};
  int events = 0;
  for (int tick = 0; tick < 5; ++tick) {
    s.time = 0.1 * tick;
    events += static_cast<int>(m.update(s, 0).size());
  }
  EXPECT_EQ(events, 1);
  s.agents[1].box.x = 0.5;  // b now overlaps too: a new agent, a new event
  const auto ev = m.update(s, 0);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].agent_id, "b");
  EXPECT_EQ(m.collidedAgents(), 2u);
  s.agents.clear();
  EXPECT_TRUE(m.update(s, 0).empty());
  s.agents = {car("a", 5.0, 0, 0, 0.0)};  // a again after separating: still counted once
  EXPECT_TRUE(m.update(s, 0).empty());
}

TEST(CollisionMonitor, SeparatedAgentsGiveNothing) {
  CollisionMonitor m;
  Scene s = egoScene(0, 0, 0.4, 10.0);
  s.agents = {car("ahead", 12, 5, 0.4, 10), car("beside", 1.0, 3.5, 0.4, 10)};
  EXPECT_TRUE(m.update(s, 0).empty());
  EXPECT_TRUE(collidingAgents(s).empty());
}

TEST(CollisionMonitor, HeadOnPassAt40MetresPerSecondBetweenTicksIsCaught) {
  // Ego and a motorcycle close at 80 m/s: 8 m per 0.1 s tick, more than the 6.3 m over which
  // their boxes overlap, so the ticks themselves never see a contact.
  Scene before = egoScene(0, 0, 0, 40.0);  // box centre at x = 1.3
  before.agents = {car("moto", 4.6, 0.0, kPi, 40.0, 2.2, 0.9)};
  Scene after = egoScene(4, 0, 0, 40.0);
  after.time = 0.1;
  after.agents = {car("moto", 0.6, 0.0, kPi, 40.0, 2.2, 0.9)};
  ASSERT_FALSE(boxesOverlap(before.ego_box, before.agents[0].box));
  ASSERT_FALSE(boxesOverlap(after.ego_box, after.agents[0].box));
  CollisionMonitor sampled_only;  // what a per-tick test would see: nothing
  EXPECT_TRUE(sampled_only.update(after, 0).empty());

  CollisionMonitor m;
  EXPECT_TRUE(m.update(before, 0).empty());
  const auto ev = m.update(after, 0);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].agent_id, "moto");
  EXPECT_EQ(ev[0].kind, "active_front");
  EXPECT_TRUE(ev[0].at_fault);
  EXPECT_GT(ev[0].time, 0.0);
  EXPECT_LT(ev[0].time, 0.1);
  // Passing side by side in the next lane at the same speeds is no contact.
  CollisionMonitor beside;
  before.agents[0].box.y = after.agents[0].box.y = 3.5;
  EXPECT_TRUE(beside.update(before, 0).empty());
  EXPECT_TRUE(beside.update(after, 0).empty());
}

TEST(CollisionMonitor, SweptSubstepsGrowWithSpeed) {
  const Box2 ego0{0, 0, 0, 4, 2}, ego1{4, 0, 0, 4, 2};
  const Box2 ped{10, 0, 0, 0.5, 0.6};
  EXPECT_EQ(sweepSubsteps(ego0, ego0, ped, ped), 1);
  EXPECT_EQ(sweepSubsteps(ego0, ego1, ped, ped), 32);  // 4 m / (0.25 * 0.5 m)
  const Box2 mid = interpolateBox(Box2{0, 0, 3.0, 4, 2}, Box2{2, 2, -3.0, 4, 2}, 0.5);
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_NEAR(std::abs(mid.yaw), kPi, 1e-9);  // the short way round through pi
}

}  // namespace
}  // namespace invd
