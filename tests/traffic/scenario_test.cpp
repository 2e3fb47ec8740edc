#include "sim/traffic/scenario.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/traffic/maps.h"

namespace invd {
namespace {

ScenarioSpec base() {
  ScenarioSpec s;
  s.name = "t";
  s.file = "t.yaml";
  s.duration = 20;
  s.ego.route.edges = {"eb1", "eb2"};
  s.ego.depart_pos = 10;
  return s;
}

std::string errorOf(ScenarioSpec s, const RoadNetwork& net) {
  try {
    resolveAndCheck(s, net);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioCheck, AcceptsAValidScenarioAndResolvesFromTo) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  EXPECT_EQ(errorOf(base(), net), "");
  ScenarioSpec s = base();
  s.ego.route = {{}, "eb0", "eb3"};
  resolveAndCheck(s, net);
  EXPECT_EQ(s.ego.route.edges.size(), 4u);
}

// An OpenStreetMap-style edge whose lane 0 is a sidewalk: the ego departs on the rightmost lane
// that allows passenger cars, and a sidewalk lane is refused with the lanes that allow cars.
TEST(ScenarioCheck, DepartLaneDefaultsToTheRightmostCarLane) {
  std::ifstream in(test::mapPath("arterial"));
  const std::string sidewalked = testing::TempDir() + "/arterial_sidewalk.net.xml";
  std::ofstream out(sidewalked);
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find("<lane id=\"eb1_0\"");
    if (at != std::string::npos) line.insert(at + 6, "allow=\"pedestrian\" ");
    out << line << "\n";
  }
  out.close();
  const RoadNetwork net = RoadNetwork::load(sidewalked);
  ScenarioSpec s = base();
  resolveAndCheck(s, net);
  EXPECT_EQ(s.ego.depart_lane, 1);
  s = base();
  s.ego.depart_lane = 0;
  const std::string e = errorOf(s, net);
  EXPECT_NE(e.find("lane 0 of edge 'eb1' does not allow passenger cars; lanes that do: 1"),
            std::string::npos)
      << e;
  ScenarioSpec plain = base();
  resolveAndCheck(plain, RoadNetwork::load(test::mapPath("arterial")));
  EXPECT_EQ(plain.ego.depart_lane, 0);
}

TEST(ScenarioCheck, ErrorsNameFileAndKey) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  ScenarioSpec s = base();
  s.ego.route.edges = {"eb1", "zz"};
  EXPECT_NE(errorOf(s, net).find("t.yaml: ego.route: edge 'zz'"), std::string::npos);
  s = base();
  s.ego.route.edges = {"eb1", "eb3"};
  EXPECT_NE(errorOf(s, net).find("no connection"), std::string::npos);
  s = base();
  s.ego.depart_lane = 5;
  EXPECT_NE(errorOf(s, net).find("ego.depart_lane"), std::string::npos);
  s = base();
  s.ego.depart_pos = 1e4;
  EXPECT_NE(errorOf(s, net).find("ego.depart_pos"), std::string::npos);
  s = base();
  s.ego.route = {{}, "eb3", "nowhere"};
  EXPECT_NE(errorOf(s, net).find("ego.route"), std::string::npos);
  s = base();
  s.events.push_back({1.0, "brake", "ghost"});
  EXPECT_NE(errorOf(s, net).find("events[0].target"), std::string::npos);
  s = base();
  s.events.push_back({99.0, "brake", "lead"});
  EXPECT_NE(errorOf(s, net).find("events[0].at"), std::string::npos);
  s = base();
  s.ego.arrival_pos = 1e4;
  EXPECT_NE(errorOf(s, net).find("ego.arrival_pos"), std::string::npos);
}

TEST(ScenarioCheck, ActorsDefaultToTheEgoRoute) {
  const RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  ScenarioSpec s = base();
  s.actors.push_back({});
  s.actors[0].id = "lead";
  s.actors[0].depart_pos = 40;
  resolveAndCheck(s, net);
  EXPECT_EQ(s.actors[0].route.edges, s.ego.route.edges);
}

}  // namespace
}  // namespace invd
