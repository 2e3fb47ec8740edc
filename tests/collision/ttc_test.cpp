#include "sim/collision/ttc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sim/collision/box_overlap.h"
#include "test_scene.h"

namespace invd {
namespace {

using testing_scene::car;
using testing_scene::egoScene;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Brute force: every grid time, every agent that is not skipped.
double bruteTtc(const Scene& s) {
  if (s.ego.speed < kTtcStoppedSpeed) return kInf;
  const Vec2 ve = s.ego.speed * Vec2(std::cos(s.ego_box.yaw), std::sin(s.ego_box.yaw));
  for (int k = 1; k <= 30; ++k) {
    const double t = 0.1 * k;
    Box2 e = s.ego_box;
    e.x += ve.x() * t, e.y += ve.y() * t;
    for (const Agent& a : s.agents) {
      if (isBehind(s.ego.pose, a.box.centre()) || boxesOverlapFcl(s.ego_box, a.box)) continue;
      Box2 b = a.box;
      b.x += a.velocity.x() * t, b.y += a.velocity.y() * t;
      if (boxesOverlapFcl(e, b)) return t;
    }
  }
  return kInf;
}

TEST(Ttc, HeadOnClosingPair) {
  Scene s = egoScene(0, 0, 0, 10.0);
  s.agents = {car("oncoming", 50, 0.2, kPi, 10.0)};
  // Ego front at x = 3.342, agent front at 48: gap 44.658 m closing at 20 m/s.
  const double expected = (48.0 - 3.342) / 20.0;
  const double ttc = timeToCollision(s);
  EXPECT_GE(ttc, expected - 1e-9);
  EXPECT_LE(ttc, expected + 0.1 + 1e-9);
  EXPECT_NEAR(ttc, 2.3, 1e-9);
}

TEST(Ttc, SameTimeWhenRotatedAndFarFromOrigin) {
  const double yaw = 2.1;
  const Vec2 f(std::cos(yaw), std::sin(yaw));
  Scene s = egoScene(3000, -1200, yaw, 10.0);
  const Vec2 c = s.ego.pose.position() + 50 * f;
  s.agents = {car("oncoming", c.x(), c.y(), yaw + kPi, 10.0)};
  EXPECT_NEAR(timeToCollision(s), 2.3, 1e-9);
}

TEST(Ttc, InfinityWhenDivergingBeyondHorizonOrStopped) {
  Scene s = egoScene(0, 0, 0, 10.0);
  s.agents = {car("faster_ahead", 12, 0, 0, 15.0), car("leaving", 8, 4, 1.2, 10.0),
              car("far", 200, 0, kPi, 10.0)};
  EXPECT_EQ(timeToCollision(s), kInf);
  Scene stopped = egoScene(0, 0, 0, 0.05);
  stopped.agents = {car("oncoming", 10, 0, kPi, 10.0)};
  EXPECT_EQ(timeToCollision(stopped), kInf);
}

TEST(Ttc, SlowerLeadAndCrossingAgent) {
  Scene s = egoScene(0, 0, 0, 10.0);
  s.agents = {car("lead", 3.342 + 2.0 + 4.95, 0, 0, 5.0)};  // 4.95 m gap, closing at 5 m/s
  EXPECT_NEAR(timeToCollision(s), 1.0, 1e-9);
  s.agents = {car("crossing", 20, -15, kPi / 2, 10.0)};
  const double t = timeToCollision(s);
  EXPECT_LT(t, 3.0);
  EXPECT_DOUBLE_EQ(t, bruteTtc(s));
}

TEST(Ttc, SkipsAgentsBehindAndAlreadyColliding) {
  Scene s = egoScene(0, 0, 0, 5.0);
  s.agents = {car("fast_follower", -8, 0, 0, 15.0), car("overlapping", 4.5, 0, 0, 0.0)};
  EXPECT_EQ(timeToCollision(s), kInf);
}

TEST(Ttc, MatchesBruteForceOnRandomScenes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-40, 40), yaw(-kPi, kPi), speed(0, 15);
  int finite = 0;
  for (int i = 0; i < 300; ++i) {
    Scene s = egoScene(pos(rng), pos(rng), yaw(rng), speed(rng));
    for (int j = 0; j < 20; ++j)
      s.agents.push_back(car("a" + std::to_string(j), pos(rng), pos(rng), yaw(rng), speed(rng)));
    const double brute = bruteTtc(s);
    finite += std::isfinite(brute);
    EXPECT_EQ(timeToCollision(s), brute) << "scene " << i;
  }
  EXPECT_GT(finite, 30);
}

}  // namespace
}  // namespace invd
