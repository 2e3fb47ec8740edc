// The SUMO bridge against the real libsumo, on small scenarios.
#include "sim/traffic/traffic_sim.h"

#include <gtest/gtest.h>

#include "sim/world/frames.h"
#include "tests/traffic/maps.h"

namespace invd {
namespace {

struct Fixture {
  RoadNetwork net = RoadNetwork::load(test::mapPath("arterial"));
  ExtractedMap map = extractMap(net);
  ScenarioSpec spec;
  Fixture() {
    spec.name = "t";
    spec.file = "t.yaml";
    spec.duration = 20;
    spec.ego.route.edges = {"eb1", "eb2"};
    spec.ego.depart_pos = 60;
    spec.ego.depart_speed = 8;
  }
};

const Agent* find(const Scene& s, const std::string& id) {
  for (const auto& a : s.agents)
    if (a.id == id) return &a;
  return nullptr;
}

TEST(TrafficSim, ExpertEgoMovesAlongItsRouteAndActorsAppear) {
  Fixture f;
  f.spec.actors.push_back({"lead", "truck", {}, 90, 0, 8, -1});
  resolveAndCheck(f.spec, f.net);
  TrafficOptions o;
  o.sumo_drives_ego = true;
  TrafficSim sim(f.spec, f.net, f.map, 1, o);
  const double s0 = sim.scene().route_progress;
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(sim.step(nullptr));
  EXPECT_NEAR(sim.scene().time, 2.0, 1e-6);
  EXPECT_GT(sim.scene().route_progress - s0, 10.0);
  const Agent* lead = find(sim.scene(), "lead");
  ASSERT_NE(lead, nullptr);
  EXPECT_EQ(lead->cls, AgentClass::truck);
  EXPECT_NEAR(lead->box.length, 8.0, 1e-6);
  // The truck is ahead of the ego, in its lane.
  const Vec2 rel = worldToEgo(sim.scene().ego.pose, lead->box.centre());
  EXPECT_GT(rel.x(), 5.0);
  EXPECT_LT(std::abs(rel.y()), 1.0);
}

TEST(TrafficSim, TrafficReactsToTheInjectedEgo) {
  // The ego is held still by the closed loop; a car behind it on a one-lane road must stop.
  Fixture f;
  f.net = RoadNetwork::load(test::mapPath("tjunction"));
  f.map = extractMap(f.net);
  f.spec.ego.route.edges = {"W2J", "J2E"};
  f.spec.ego.depart_speed = 0;
  f.spec.actors.push_back({"follower", "car", {}, 20, 0, 10, -1});
  resolveAndCheck(f.spec, f.net);
  TrafficSim sim(f.spec, f.net, f.map, 1, TrafficOptions{});
  EgoState ego = sim.scene().ego;
  ego.speed = 0;
  for (int i = 0; i < 150; ++i) ASSERT_TRUE(sim.step(&ego));
  const Agent* follower = find(sim.scene(), "follower");
  ASSERT_NE(follower, nullptr);
  EXPECT_LT(follower->speed, 0.1);
  const Vec2 rel = worldToEgo(ego.pose, follower->box.centre());
  EXPECT_LT(rel.x(), -2.0);  // behind the rear axle, not driven through the ego
}

TEST(TrafficSim, LeadBrakeEventStopsTheLead) {
  Fixture f;
  f.spec.actors.push_back({"lead", "car", {}, 100, 0, 10, -1});
  f.spec.events.push_back({1.0, "brake", "lead", 6.0});
  resolveAndCheck(f.spec, f.net);
  TrafficOptions o;
  o.sumo_drives_ego = true;
  TrafficSim sim(f.spec, f.net, f.map, 1, o);
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(sim.step(nullptr));
  const Agent* lead = find(sim.scene(), "lead");
  ASSERT_NE(lead, nullptr);
  EXPECT_LT(lead->speed, 0.1);
}

TEST(TrafficSim, PedestrianEventPutsSomeoneOnTheCrossingAhead) {
  Fixture f;
  f.net = RoadNetwork::load(test::mapPath("ped_street"));
  f.map = extractMap(f.net);
  f.spec.ego = {};
  const std::string zebra = ":P2_c0";
  ASSERT_NE(f.net.edge(zebra), nullptr);
  const auto& crossed = f.net.edge(zebra)->crossing_edges;
  ASSERT_FALSE(crossed.empty());
  f.spec.ego.route.edges = {crossed.front()};
  f.spec.ego.depart_lane = 1;
  f.spec.events.push_back({0.5, "pedestrian_crossing", "", 6.0, -1, zebra, 1.4});
  resolveAndCheck(f.spec, f.net);
  TrafficOptions o;
  o.sumo_drives_ego = true;
  o.scene_map = true;
  TrafficSim sim(f.spec, f.net, f.map, 1, o);
  bool seen = false;
  for (int i = 0; i < 30 && !seen; ++i) {
    ASSERT_TRUE(sim.step(nullptr));
    for (const auto& a : sim.scene().agents) seen |= a.cls == AgentClass::pedestrian;
  }
  EXPECT_TRUE(seen);
  bool crossing_in_scene = false;
  for (const auto& m : sim.scene().map) crossing_in_scene |= m.cls == MapClass::ped_crossing;
  EXPECT_TRUE(crossing_in_scene);
}

}  // namespace
}  // namespace invd

namespace invd {
namespace {

TEST(TrafficSim, TheEgoSumoHoldsIsTheEgoTheLoopScores) {
  Fixture f;
  resolveAndCheck(f.spec, f.net);
  TrafficSim sim(f.spec, f.net, f.map, 0, TrafficOptions{});
  EgoState next = sim.scene().ego;
  for (int i = 0; i < 10; ++i) {  // steps check agreement themselves (they would throw)
    next.pose.x += 0.8;
    next.pose.yaw += 0.01;
    ASSERT_TRUE(sim.step(&next));
    EXPECT_NEAR(sim.scene().ego.pose.x, next.pose.x, 1e-9);
  }
  // The check itself: within 0.1 m it passes; beyond, the message names both poses.
  const EgoGeometry g;
  const Pose2 pose{100, 50, 0};
  const Vec2 front(100 + g.frontOffset(), 50);
  EXPECT_EQ(egoAgreementError(front + Vec2(0.05, 0.05), 90, pose, g, 1.0), "");
  const std::string e = egoAgreementError(front + Vec2(0.2, 0), 90, pose, g, 1.0);
  EXPECT_NE(e.find("two egos"), std::string::npos) << e;
  EXPECT_NE(e.find("(103.542, 50.000"), std::string::npos) << e;  // SUMO's
  EXPECT_NE(e.find("(103.342, 50.000"), std::string::npos) << e;  // the loop's
  EXPECT_NE(e.find("0.200 m apart"), std::string::npos) << e;
}

}  // namespace
}  // namespace invd
