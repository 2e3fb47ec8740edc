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
