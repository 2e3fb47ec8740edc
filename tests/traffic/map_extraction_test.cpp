#include "sim/traffic/map_extraction.h"

#include <gtest/gtest.h>

#include "tests/traffic/maps.h"

namespace invd {
namespace {

int count(const ExtractedMap& m, MapClass c) {
  int n = 0;
  for (const auto& e : m.elements) n += e.cls == c;
  return n;
}

TEST(MapExtraction, ArterialHasDividersAndBoundaries) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  const ExtractedMap m = extractMap(net);
  // Two lanes per direction: a lane divider per edge plus a centre divider per two-way road.
  EXPECT_GT(count(m, MapClass::divider), 8);
  EXPECT_GT(count(m, MapClass::boundary), 8);
  EXPECT_EQ(count(m, MapClass::ped_crossing), 0);
  EXPECT_FALSE(m.drivable.lanes.empty());
  EXPECT_FALSE(m.drivable.junctions.empty());
  for (const auto& e : m.elements) EXPECT_GE(e.points.size(), 2u);
}

TEST(MapExtraction, DividerLiesBetweenTheTwoLanes) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  const ExtractedMap m = extractMap(net);
  const NetEdge* e = net.edge("eb1");
  const Vec2 mid = 0.5 * (e->lanes[0].shape.front() + e->lanes[1].shape.front());
  double best = 1e9;
  for (const auto& el : m.elements)
    if (el.cls == MapClass::divider) best = std::min(best, (el.points.front() - mid).norm());
  EXPECT_LT(best, 0.2);
}

TEST(MapExtraction, CrossingsAreClosedPolygons) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("ped_street"));
  const ExtractedMap m = extractMap(net);
  ASSERT_GT(count(m, MapClass::ped_crossing), 0);
  for (const auto& e : m.elements)
    if (e.cls == MapClass::ped_crossing) {
      EXPECT_TRUE(e.closed);
      EXPECT_EQ(e.points.size(), 4u);
    }
}

TEST(MapExtraction, NearSelectsByDistance) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  const ExtractedMap m = extractMap(net);
  const Vec2 p = net.edge("eb1")->lanes[0].shape.front();
  const auto close = m.near(p, 45);
  EXPECT_FALSE(close.empty());
  EXPECT_LT(close.size(), m.elements.size());
  EXPECT_TRUE(m.near(Vec2(1e6, 1e6), 45).empty());
}

}  // namespace
}  // namespace invd
