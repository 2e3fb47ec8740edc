// The agent-removal probe on hand-made scenes with a known answer: a planner that stops 6 m
// behind a lead vehicle and otherwise drives on at 10 m/s.
#include <gtest/gtest.h>

#include "planner/invdriver/eval/agent_removal_probe.h"

namespace invd {
namespace {

DatasetSample withAgent(AgentClass cls, double x, double y) {
  DatasetSample s;
  SampleAgent a;
  a.id = "a";
  a.cls = cls;
  a.box = {x, y, 0.0, 4.5, 1.8};
  s.agents.push_back(a);
  return s;
}

std::vector<Vec2> stopsBehindALead(const DatasetSample& s) {
  const int lead = leadVehicle(s);
  std::vector<Vec2> plan;
  for (int k = 1; k <= 6; ++k) {
    double x = 5.0 * k;
    if (lead >= 0) x = std::min(x, s.agents[size_t(lead)].box.x - 6.0);
    plan.emplace_back(x, 0.0);
  }
  return plan;
}

TEST(AgentRemovalProbe, AStoppedLeadGivesTheKnownAnswer) {
  AgentRemovalProbe probe;
  probe.add(withAgent(AgentClass::car, 12.0, 0.3), stopsBehindALead);
  const auto r = probe.result();
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(r["samples"], 1);
  // With the lead: 5, 6, 6, 6, 6, 6 m; without: 5, 10, ..., 30 m.
  EXPECT_NEAR(r["moved_m_median"].get<double>(), 70.0 / 6.0, 1e-9);
  EXPECT_NEAR(r["longer_m_median"].get<double>(), 24.0, 1e-9);
  EXPECT_NEAR(r["lead_distance_m_median"].get<double>(), 12.0, 1e-9);
}

TEST(AgentRemovalProbe, OnlyAVehicleAheadInTheEgoLaneIsALead) {
  EXPECT_EQ(leadVehicle(withAgent(AgentClass::car, 12.0, 3.5)), -1);         // next lane
  EXPECT_EQ(leadVehicle(withAgent(AgentClass::car, -8.0, 0.0)), -1);         // behind
  EXPECT_EQ(leadVehicle(withAgent(AgentClass::car, 35.0, 0.0)), -1);         // too far
  EXPECT_EQ(leadVehicle(withAgent(AgentClass::pedestrian, 10.0, 0.0)), -1);  // not a vehicle
  EXPECT_EQ(leadVehicle(withAgent(AgentClass::truck, 20.0, -1.0)), 0);
  AgentRemovalProbe probe;
  probe.add(withAgent(AgentClass::car, 12.0, 3.5), stopsBehindALead);
  EXPECT_TRUE(probe.result().is_null());
}

}  // namespace
}  // namespace invd
