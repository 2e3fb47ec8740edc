// The closed loop end to end on the committed scenarios, with the real SUMO, FCL and metrics.
#include "sim/loop/scenario_runner.h"

#include <gtest/gtest.h>

#include "planner/baselines.h"
#include "sim/loop/results.h"
#include "sim/metrics/scenario_metrics.h"

namespace invd {
namespace {

std::string path(const std::string& rel) { return std::string(INVD_SOURCE_DIR) + "/" + rel; }

struct Loaded {
  ScenarioSpec spec;
  RoadNetwork net;
  ExtractedMap map;
  explicit Loaded(const std::string& file)
      : spec(loadScenario(file)), net(RoadNetwork::load(spec.map_path)), map(extractMap(net)) {
    resolveAndCheck(spec, net);
  }
};

ScenarioRun run(const std::string& file, const std::string& planner, int seed = 0) {
  Loaded l(file);
  const LoopConfig loop;
  auto p = makeBaselinePlanner(planner);
  return runScenario({l.spec, l.net, l.map, seed, loop, false}, *p);
}

TEST(ClosedLoop, IdmDrivesTheSmokeSuiteSafely) {
  for (const auto& f : loadSuite(path("scenarios/suites/smoke.yaml")).scenario_files) {
    const ScenarioRun r = run(f, "idm");
    ASSERT_EQ(r.status, "ok") << r.error;
    const ScenarioMetrics m = computeMetrics(r.record);
    EXPECT_EQ(m.collisions, 0) << f;
    EXPECT_GE(m.route_completion, 0.95) << f;
    EXPECT_EQ(m.off_road, 0) << f;
    EXPECT_EQ(m.red_light, 0) << f;
    EXPECT_FALSE(std::isnan(m.progress_ratio)) << "the expert reference ran";
  }
}

TEST(ClosedLoop, ConstantVelocityHitsTheBrakingLeadOnceAtFault) {
  const ScenarioRun r = run(path("scenarios/smoke/smoke-arterial-lead-brake.yaml"),
                            "constant-velocity");
  ASSERT_EQ(r.status, "ok") << r.error;
  int events = 0;
  for (const auto& t : r.record.ticks)
    for (const auto& c : t.new_collisions) {
      ++events;
      EXPECT_EQ(c.agent_id, "lead");
      EXPECT_TRUE(c.at_fault);
    }
  EXPECT_EQ(events, 1);
  const ScenarioMetrics m = computeMetrics(r.record);
  EXPECT_EQ(m.collisions, 1);
  EXPECT_EQ(m.at_fault_collisions, 1);
  EXPECT_LT(m.driving_score, 0.61);
}

TEST(ClosedLoop, SumoExpertFinishesEveryDefaultRoute) {
  for (const auto& f : loadSuite(path("scenarios/suites/default.yaml")).scenario_files) {
    const ScenarioRun r = run(f, "sumo-expert");
    ASSERT_EQ(r.status, "ok") << f << ": " << r.error;
    EXPECT_TRUE(r.record.route_completed) << f;
  }
}

TEST(ClosedLoop, SameScenarioAndSeedGiveIdenticalResults) {
  const std::string f = path("scenarios/events/arterial-cut-in.yaml");
  nlohmann::json a = scenarioResult("x", 3, run(f, "idm", 3));
  nlohmann::json b = scenarioResult("x", 3, run(f, "idm", 3));
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a.dump(), b.dump());
  nlohmann::json c = scenarioResult("x", 4, run(f, "idm", 4));
  c.erase("timing");
  EXPECT_NE(a["metrics"].dump(), c["metrics"].dump()) << "another seed, other traffic";
}

}  // namespace
}  // namespace invd
