#include "sim/world/frames.h"

#include <gtest/gtest.h>

#include <cmath>

namespace invd {
namespace {

TEST(Frames, SumoAngleToYaw) {
  EXPECT_NEAR(sumoAngleToYaw(0), kPi / 2, 1e-12);     // north
  EXPECT_NEAR(sumoAngleToYaw(90), 0, 1e-12);          // east
  EXPECT_NEAR(sumoAngleToYaw(180), -kPi / 2, 1e-12);  // south
  EXPECT_NEAR(std::abs(sumoAngleToYaw(270)), kPi, 1e-12);
}

TEST(Frames, YawRoundTrip) {
  for (double a = 0; a < 360; a += 7.5) EXPECT_NEAR(yawToSumoAngle(sumoAngleToYaw(a)), a, 1e-9);
}

TEST(Frames, WorldEgoRoundTrip) {
  const Pose2 ego{10, -5, 0.7};
  const Vec2 p(3, 4);
  const Vec2 q = egoToWorld(ego, worldToEgo(ego, p));
  EXPECT_NEAR((p - q).norm(), 0, 1e-12);
  // A point straight ahead of an ego facing north has x > 0, y = 0 in the ego frame.
  const Vec2 ahead = worldToEgo(Pose2{0, 0, kPi / 2}, Vec2(0, 5));
  EXPECT_NEAR(ahead.x(), 5, 1e-12);
  EXPECT_NEAR(ahead.y(), 0, 1e-12);
  const Vec2 left = worldToEgo(Pose2{0, 0, kPi / 2}, Vec2(-2, 0));
  EXPECT_NEAR(left.y(), 2, 1e-12);
}

TEST(Frames, EgoBoxCentreAheadOfRearAxle) {
  EgoGeometry g;
  const Box2 b = egoBox(Pose2{0, 0, kPi / 2}, g);
  EXPECT_NEAR(b.x, 0, 1e-12);
  EXPECT_NEAR(b.y, g.rear_axle_to_centre, 1e-12);
  EXPECT_DOUBLE_EQ(b.length, 4.084);
}

TEST(Frames, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi / 2 - 2 * kPi), -kPi / 2, 1e-12);
}

}  // namespace
}  // namespace invd
