#include "render/mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/static_scene.h"

namespace invd {
namespace {

double area(const Polyline& p, const std::vector<std::array<int, 3>>& tris) {
  double a = 0;
  for (const auto& t : tris) {
    const Vec2 u = p[t[1]] - p[t[0]], v = p[t[2]] - p[t[0]];
    a += 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
  }
  return a;
}

TEST(Mesh, EarClippingCoversConcavePolygonsInEitherOrientation) {
  Polyline l = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};  // L shape, area 4 + 2
  auto t = triangulate(l);
  EXPECT_EQ(t.size(), 4u);
  EXPECT_NEAR(area(l, t), 6.0, 1e-9);
  Polyline r(l.rbegin(), l.rend());
  EXPECT_NEAR(area(r, triangulate(r)), 6.0, 1e-9);
  Polyline with_collinear = {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_NEAR(area(with_collinear, triangulate(with_collinear)), 4.0, 1e-9);
}

TEST(Mesh, InsidePolygonAndHashAreDeterministic) {
  const Polyline sq = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(insidePolygon(sq, {1, 1}));
  EXPECT_FALSE(insidePolygon(sq, {3, 1}));
  EXPECT_EQ(hash01("veh7"), hash01("veh7"));
  EXPECT_NE(hash01("veh7"), hash01("veh8"));
  EXPECT_EQ(hash01(Vec2(10.2, 3.1), 9.0), hash01(Vec2(11.0, 4.0), 9.0));
  const double h = hash01(Vec2(-5, 7), 1.0, 3);
  EXPECT_GE(h, 0.0);
  EXPECT_LT(h, 1.0);
}

TEST(Mesh, StaticSceneIsLocalAndTiled) {
  // A straight two-lane road far from the world origin.
  const double x0 = 12000, y0 = -8000;
  DrivableArea area;
  area.lanes.push_back({{x0, y0}, {x0 + 100, y0}, {x0 + 100, y0 - 3.2}, {x0, y0 - 3.2}});
  std::vector<MapElement> map = {
      {MapClass::boundary, {{x0, y0 - 3.2}, {x0 + 100, y0 - 3.2}}, false},
      {MapClass::boundary, {{x0, y0}, {x0 + 100, y0}}, false}};
  const StaticScene s = buildStaticScene(map, area, Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR(s.origin.x(), x0 + 50, 1.0);
  ASSERT_FALSE(s.mesh.vertices.empty());
  EXPECT_EQ(s.mesh.vertices.size() % 3, 0u);
  size_t covered = 0;
  for (const auto& t : s.mesh.tiles) covered += size_t(t.count);
  EXPECT_EQ(covered, s.mesh.vertices.size());
  for (const Vertex& v : s.mesh.vertices) EXPECT_LT(std::abs(v.x), 400.0f);
}

}  // namespace
}  // namespace invd
