#include "sim/traffic/network.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/traffic/maps.h"

namespace invd {
namespace {

TEST(Network, LoadsEdgesLanesAndConnections) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  const NetEdge* e = net.edge("eb1");
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->isNormal());
  EXPECT_EQ(e->carLaneCount(), 2);
  EXPECT_GT(e->length(), 100);
  EXPECT_GE(e->lanes[0].shape.size(), 2u);
  EXPECT_TRUE(net.connected("eb1", "eb2"));
  EXPECT_FALSE(net.connected("eb1", "eb3"));
  EXPECT_EQ(net.edge("nope"), nullptr);
}

TEST(Network, ShortestRouteAndOpposite) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  const auto route = net.shortestRoute("eb0", "eb3");
  ASSERT_EQ(route.size(), 4u);
  EXPECT_EQ(route.front(), "eb0");
  EXPECT_EQ(route.back(), "eb3");
  for (size_t i = 1; i < route.size(); ++i) EXPECT_TRUE(net.connected(route[i - 1], route[i]));
  const NetEdge* opp = net.opposite(*net.edge("eb1"));
  ASSERT_NE(opp, nullptr);
  EXPECT_EQ(opp->from, net.edge("eb1")->to);
}

TEST(Network, SidewalksAndCrossingsAreRecognised) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("ped_street"));
  int crossings = 0, sidewalks = 0;
  for (const auto& e : net.edges()) {
    crossings += e.function == "crossing";
    for (const auto& l : e.lanes) sidewalks += e.isNormal() && l.allows_pedestrian && !l.allows_car;
  }
  EXPECT_GT(crossings, 0);
  EXPECT_GT(sidewalks, 0);
}

TEST(Network, BadFilesNameTheFile) {
  const std::string bad = testing::TempDir() + "/broken.net.xml";
  std::ofstream(bad) << "<net><edge id='a'>";
  try {
    RoadNetwork::load(bad);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.net.xml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RoadNetwork::load(testing::TempDir() + "/missing.net.xml"), std::runtime_error);
}

}  // namespace
}  // namespace invd
