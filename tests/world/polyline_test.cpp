#include "sim/world/polyline.h"

#include <gtest/gtest.h>

namespace invd {
namespace {

TEST(Polyline, ProjectGivesArcLengthAndSignedLateral) {
  const Polyline line{{0, 0}, {10, 0}, {10, 10}};
  const auto s = arcLengths(line);
  EXPECT_DOUBLE_EQ(s.back(), 20);
  const Projection left = project(line, s, Vec2(4, 2));
  EXPECT_NEAR(left.s, 4, 1e-12);
  EXPECT_NEAR(left.lateral, 2, 1e-12);
  const Projection right = project(line, s, Vec2(12, 5));
  EXPECT_NEAR(right.s, 15, 1e-12);
  EXPECT_NEAR(right.lateral, -2, 1e-12);
}

TEST(Polyline, PointAtAndHeading) {
  const Polyline line{{0, 0}, {10, 0}, {10, 10}};
  const auto s = arcLengths(line);
  EXPECT_NEAR((pointAt(line, s, 15) - Vec2(10, 5)).norm(), 0, 1e-12);
  EXPECT_NEAR(headingAt(line, s, 15), 1.5707963267948966, 1e-12);
  EXPECT_NEAR((pointAt(line, s, 22) - Vec2(10, 12)).norm(), 0, 1e-12);  // extrapolated
}

TEST(Polyline, OffsetAndResample) {
  const Polyline line{{0, 0}, {10, 0}};
  const Polyline left = offset(line, 1.5);
  EXPECT_NEAR(left[0].y(), 1.5, 1e-12);
  EXPECT_NEAR(left[1].y(), 1.5, 1e-12);
  const Polyline r = resample(line, 11);
  ASSERT_EQ(r.size(), 11u);
  EXPECT_NEAR(r[3].x(), 3, 1e-12);
}

TEST(Polyline, CurvatureOfCircle) {
  Polyline circle;
  for (int i = 0; i <= 180; ++i) {
    const double a = i * 3.14159265358979 / 180;
    circle.emplace_back(20 * std::cos(a), 20 * std::sin(a));
  }
  const auto s = arcLengths(circle);
  EXPECT_NEAR(curvatureAt(circle, s, s.back() / 2), 1.0 / 20, 2e-3);
}

}  // namespace
}  // namespace invd

namespace invd {
namespace {

TEST(PolylineClip, KeepsTheInsideParts) {
  const Polyline line{{-40, 0}, {0, 0}, {0, 40}};  // leaves the box through the top
  const auto parts = clipToBox(line, Vec2(-30, -15), Vec2(30, 15));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_NEAR((parts[0].front() - Vec2(-30, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((parts[0].back() - Vec2(0, 15)).norm(), 0, 1e-12);
  const Polyline out_and_back{{-10, 0}, {-10, 20}, {10, 20}, {10, 0}};
  EXPECT_EQ(clipToBox(out_and_back, Vec2(-30, -15), Vec2(30, 15)).size(), 2u);
  EXPECT_TRUE(clipToBox(Polyline{{50, 50}, {60, 60}}, Vec2(-1, -1), Vec2(1, 1)).empty());
}

TEST(PolylineClip, PolygonsAreCutAtTheBox) {
  const Polyline square{{-2, -2}, {2, -2}, {2, 2}, {-2, 2}};
  const Polyline cut = clipPolygonToBox(square, Vec2(0, -10), Vec2(10, 10));
  ASSERT_EQ(cut.size(), 4u);
  for (const auto& p : cut) EXPECT_GE(p.x(), -1e-12);
  EXPECT_TRUE(clipPolygonToBox(square, Vec2(5, 5), Vec2(6, 6)).empty());
  const Polyline ring = resampleClosed(square, 8);
  ASSERT_EQ(ring.size(), 8u);
  EXPECT_NEAR((ring[2] - Vec2(2, -2)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace invd
