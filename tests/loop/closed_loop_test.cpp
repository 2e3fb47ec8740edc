// The closed loop end to end on the committed scenarios, with the real SUMO, FCL and metrics.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "planner/baselines.h"
#include "planner/planner_factory.h"
#include "sim/loop/run_result.h"
#include "sim/loop/scenario_runner.h"
#include "sim/metrics/scenario_metrics.h"
#include "sim/traffic/route_path.h"
#include "sim/world/frames.h"
#include "sim/world/polyline.h"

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

ScenarioRun run(const std::string& file, const std::string& planner, int seed = 0,
                const LoopConfig& loop = {}) {
  Loaded l(file);
  auto p = makePlanner(planner);
  return runScenario({l.spec, l.net, l.map, seed, loop, false}, *p);
}

std::string writeScenario(const std::string& name, const std::string& body) {
  const std::string file = testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(file) << "name: " << name << "\nmap: " << path("maps/arterial.net.xml") << "\n"
                      << body;
  return file;
}

// Drives along a world polyline at a fixed speed, wherever the route goes (privileged: it
// reads the ego pose from the scene).
class PolylinePlanner : public PrivilegedPlanner {
 public:
  PolylinePlanner(Polyline line, double speed) : line_(std::move(line)), speed_(speed) {
    s_ = arcLengths(line_);
  }
  std::string name() const override { return "polyline"; }

 protected:
  Plan planWithScene(const Observation&, const Scene& scene) override {
    const double s0 = project(line_, s_, scene.ego.pose.position()).s;
    Trajectory t;
    for (int k = 1; k <= 6; ++k)
      t.points.push_back(worldToEgo(scene.ego.pose, pointAt(line_, s_, s0 + speed_ * 0.5 * k)));
    Plan p;
    p.modes = {t};
    return p;
  }

 private:
  Polyline line_;
  std::vector<double> s_;
  double speed_;
};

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

// `invdrive bench loop` reads these: each stage's wall time is counted where it runs.
TEST(ClosedLoop, StageTimesCountEveryStageThatRan) {
  Loaded l(path("scenarios/smoke/smoke-arterial-straight.yaml"));
  auto idm = makePlanner("idm");
  const RunRecord rec = runClosedLoop({l.spec, l.net, l.map, 0, LoopConfig{}, false}, *idm);
  ASSERT_FALSE(rec.ticks.empty());
  EXPECT_GT(rec.stage_ms.sumo, 0);
  EXPECT_GT(rec.stage_ms.control, 0);
  EXPECT_GT(rec.stage_ms.collision, 0);
  EXPECT_GT(rec.stage_ms.planner, 0);
  EXPECT_EQ(rec.stage_ms.render, 0) << "idm asks for no images";
  double planned = 0;
  for (double ms : rec.planner_ms) planned += ms;
  EXPECT_LE(rec.stage_ms.planner, planned + 1e-6) << "planner_ms also holds the observation";
  auto expert = makePlanner("sumo-expert");
  const RunRecord by_sumo = runClosedLoop({l.spec, l.net, l.map, 0, LoopConfig{}, false}, *expert);
  EXPECT_GT(by_sumo.stage_ms.sumo, 0);
  EXPECT_EQ(by_sumo.stage_ms.control, 0) << "SUMO drives the ego";
  EXPECT_EQ(by_sumo.stage_ms.planner, 0);
}

TEST(ClosedLoop, ConstantVelocityHitsTheBrakingLeadOnceAtFault) {
  LoopConfig drive_on;
  drive_on.on_collision = "continue";
  const ScenarioRun r =
      run(path("scenarios/smoke/smoke-arterial-lead-brake.yaml"), "constant-velocity", 0, drive_on);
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

// After 1 s its plans go bad: NaN points, one point, a zero dt, or it throws a non-std value.
class FaultyPlanner : public ConstantVelocityPlanner {
 public:
  std::string name() const override { return "faulty"; }
  Plan plan(const Observation& obs) override {
    Plan p = ConstantVelocityPlanner::plan(obs);
    if (obs.time < 1.0) return p;
    switch (calls_++ % 4) {
      case 0:
        p.modes[0].points[2].x() = std::nan("");
        break;
      case 1:
        p.modes[0].points.resize(1);
        break;
      case 2:
        p.dt = 0;
        break;
      default:
        throw 42;
    }
    return p;
  }

 private:
  int calls_ = 0;
};

TEST(ClosedLoop, FaultyPlansAreCountedAndTheEgoBrakesAlongItsLane) {
  Loaded l(writeScenario("faulty",
                         "duration: 6\nego: {route: [eb1], depart_pos: 20, "
                         "depart_speed: 8}\n"));
  FaultyPlanner planner;
  const ScenarioRun r = runScenario({l.spec, l.net, l.map, 0, LoopConfig{}, false}, planner);
  ASSERT_EQ(r.status, "ok") << r.error;
  EXPECT_EQ(r.record.ended_by, "duration");  // the run goes on to its end
  const int calls = int(r.record.planner_ms.size());
  EXPECT_GE(r.record.planner_faults, calls - 3);  // every call from t = 1 s on
  EXPECT_GT(r.record.planner_faults, 4);
  EXPECT_NE(r.record.first_fault.find("not finite"), std::string::npos) << r.record.first_fault;
  EXPECT_LT(r.record.ticks.back().speed, 0.1);  // braked to a stop
  for (const auto& t : r.record.ticks) EXPECT_TRUE(t.in_corridor && !t.off_road);
  const ScenarioMetrics m = computeMetrics(r.record);
  EXPECT_EQ(m.planner_faults, r.record.planner_faults);
  EXPECT_NEAR(m.planner_fault_rate, double(r.record.planner_faults) / calls, 1e-12);
  EXPECT_EQ(m.success, 0);
  const auto j = scenarioResult("faulty", 0, r);
  EXPECT_EQ(j["metrics"]["planner_faults"], r.record.planner_faults);
  EXPECT_TRUE(j.contains("first_planner_fault"));
}

TEST(ClosedLoop, ACollisionEndsTheDriveWithTheRouteReachedSoFar) {
  const std::string f = path("scenarios/smoke/smoke-arterial-lead-brake.yaml");
  const ScenarioRun ended = run(f, "constant-velocity");
  ASSERT_EQ(ended.status, "ok") << ended.error;
  EXPECT_EQ(ended.record.ended_by, "collision");
  ASSERT_FALSE(ended.record.ticks.empty());
  EXPECT_EQ(ended.record.ticks.back().new_collisions.size(), 1u);  // the last tick is the hit
  const ScenarioMetrics m = computeMetrics(ended.record);
  EXPECT_FALSE(ended.record.route_completed);
  EXPECT_LT(m.route_completion, 1.0);
  EXPECT_EQ(m.collisions, 1);
  EXPECT_EQ(m.success, 0);
  // Today's behaviour on request: it drives through the car and reaches the end.
  LoopConfig drive_on;
  drive_on.on_collision = "continue";
  const ScenarioRun through = run(f, "constant-velocity", 0, drive_on);
  EXPECT_NE(through.record.ended_by, "collision");
  EXPECT_GT(through.record.ticks.size(), ended.record.ticks.size());
  EXPECT_GT(computeMetrics(through.record).route_completion, m.route_completion);
}

TEST(ClosedLoop, KeepingStraightWhereTheRouteTurnsIsARouteDeviation) {
  const std::string f = path("scenarios/smoke/smoke-arterial-right-signalized.yaml");
  Loaded l(f);
  LaidOutRoute route = layOutRoute(l.net, l.spec.ego.route.edges, l.spec.ego.depart_lane);
  ASSERT_EQ(route.junction_spans.size(), 1u);
  const double last = l.net.edge(l.spec.ego.route.edges.back())->length();
  trimPath(route.path, route.path.length() - last + l.spec.ego.arrival_pos);  // as the sim does
  const ScenarioRun r = run(f, "constant-velocity");
  ASSERT_EQ(r.status, "ok") << r.error;
  EXPECT_EQ(r.record.ended_by, "route_deviation");
  const ScenarioMetrics m = computeMetrics(r.record);
  // The route is measured from the ego front at departure (depart_pos along its first edge).
  const double start_front = route.path.length() - r.record.route_length;
  const double junction_end_share =
      (route.junction_spans[0].second - start_front) / r.record.route_length;
  EXPECT_LT(m.route_completion, junction_end_share);
  EXPECT_GT(m.route_completion, 0.0);
  int outside = 0;
  for (const auto& t : r.record.ticks) outside += !t.in_corridor;
  EXPECT_GE(outside, 20);  // more than 2 s outside before it ended
}

TEST(ClosedLoop, DrivingInTheOncomingLaneIsWrongWayAndEarnsNothing) {
  const std::string f = writeScenario(
      "wrong-way", "duration: 15\nego: {route: [eb1, eb2], depart_pos: 60, depart_speed: 10}\n");
  Loaded l(f);
  Polyline oncoming = l.net.lane("wb1_1")->shape;  // the westbound lane by the centre line
  std::reverse(oncoming.begin(), oncoming.end());  // ... driven eastbound
  PolylinePlanner planner(oncoming, 10.0);
  const ScenarioRun r = runScenario({l.spec, l.net, l.map, 0, LoopConfig{}, false}, planner);
  ASSERT_EQ(r.status, "ok") << r.error;
  ScenarioMetrics m = computeMetrics(r.record);
  EXPECT_GE(m.wrong_way, 1);
  EXPECT_GT(m.wrong_way_m, 3.0);
  EXPECT_EQ(m.off_road, 0) << "the oncoming lane is road";
  EXPECT_EQ(r.record.ended_by, "route_deviation");  // it left the corridor for 2 s
  EXPECT_EQ(m.success, 0);

  // With a corridor wide enough to hold the oncoming lane, only the wrong-way rule is left:
  // the drive goes on, and none of the route progress made while wrong-way is credited.
  LoopConfig wide;
  wide.corridor_tolerance = 8.0;
  const ScenarioRun w = runScenario({l.spec, l.net, l.map, 0, wide, false}, planner);
  ASSERT_EQ(w.status, "ok") << w.error;
  EXPECT_NE(w.record.ended_by, "route_deviation");
  m = computeMetrics(w.record);
  double reached = 0, wrong_progress = 0;
  const auto& ticks = w.record.ticks;
  for (size_t i = 1; i < ticks.size(); ++i) {
    reached = std::max(reached, ticks[i].route_progress - ticks[0].route_progress);
    if (ticks[i].wrong_way)
      wrong_progress += std::max(0.0, ticks[i].route_progress - ticks[i - 1].route_progress);
  }
  EXPECT_GT(wrong_progress, 80.0);
  EXPECT_GT(m.wrong_way_m, 80.0);
  EXPECT_LE(m.progress_m, reached - wrong_progress + 1e-6);
  EXPECT_LT(m.route_completion, 0.25);
  EXPECT_DOUBLE_EQ(m.cls, 0.0);  // far more than 6 m wrong-way in 1 s
}

TEST(ClosedLoop, EveryEventIsAccountedFor) {
  const std::string f =
      writeScenario("no-leader",
                    "duration: 6\nego: {route: [eb1], depart_pos: 20, depart_speed: 8}\n"
                    "events:\n  - {at: 1.0, type: brake, target: lead}\n"
                    "  - {at: 5.9, type: brake, target: lead}\n");
  const ScenarioRun r = run(f, "idm");
  ASSERT_EQ(r.status, "ok") << r.error;
  ASSERT_EQ(r.record.events.size(), 2u);
  EXPECT_FALSE(r.record.events[0].applied);
  EXPECT_NE(r.record.events[0].reason.find("no leader"), std::string::npos)
      << r.record.events[0].reason;
  EXPECT_NEAR(r.record.events[0].time, 1.0, 1e-9);
  EXPECT_EQ(computeMetrics(r.record).events_skipped, 2);  // the second came after the end
  const nlohmann::json j = scenarioResult("no-leader", 0, r);
  EXPECT_EQ(j["events"][0]["status"], "skipped");
  EXPECT_EQ(j["metrics"]["events_skipped"], 2);

  const ScenarioRun lead = run(path("scenarios/smoke/smoke-arterial-lead-brake.yaml"), "idm");
  ASSERT_EQ(lead.record.events.size(), 1u);
  EXPECT_TRUE(lead.record.events[0].applied);
  EXPECT_EQ(lead.record.events[0].agent, "lead");
}

TEST(ClosedLoop, AnEventThatCanNeverApplyIsRefused) {
  Loaded ok(writeScenario("fine-events", "duration: 5\nego: {route: [eb1]}\n"));
  ScenarioSpec ghost = ok.spec;
  ghost.events = {EventSpec{1.0, "cut_in", "ghost"}};
  EXPECT_THROW(resolveAndCheck(ghost, ok.net), std::runtime_error);
  ScenarioSpec no_crossing = ok.spec;  // the arterial has no pedestrian crossings
  no_crossing.events = {EventSpec{1.0, "pedestrian_crossing", ""}};
  try {
    resolveAndCheck(no_crossing, ok.net);
    FAIL() << "accepted a crossing event on a route without crossings";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("events[0].crossing"), std::string::npos) << e.what();
  }
}

TEST(ClosedLoop, EveryResultSaysWhatEndedIt) {
  const ScenarioRun r = run(path("scenarios/smoke/smoke-arterial-straight.yaml"), "idm");
  ASSERT_EQ(r.status, "ok") << r.error;
  const nlohmann::json j = scenarioResult("x", 0, r);
  const std::string by = j["ended_by"];
  EXPECT_TRUE(by == "route_end" || by == "duration") << by;
}

TEST(ClosedLoop, SumoExpertFinishesEveryDefaultRoute) {
  const auto files = loadSuite(path("scenarios/suites/default.yaml")).scenario_files;
  size_t completed = 0;
  for (const auto& f : files) {
    const ScenarioRun r = run(f, "sumo-expert");
    ASSERT_EQ(r.status, "ok") << f << ": " << r.error;
    // Or it hit something: SUMO's driver is not collision-free (see the README's results).
    EXPECT_TRUE(r.record.route_completed || r.record.ended_by == "collision") << f;
    completed += r.record.route_completed;
  }
  // And the collisions are the exception: most routes are driven to their end.
  EXPECT_GE(4 * completed, 3 * files.size()) << completed << " of " << files.size();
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
