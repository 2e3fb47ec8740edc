// The step-wise Simulator drives the same loop as runScenario: a plan given step by step gives
// the same result JSON as the planner in the loop (timings aside).
#include "tools/pybind/step_simulator.h"

#include <gtest/gtest.h>

#include "planner/baselines.h"
#include "sim/loop/run_result.h"
#include "tools/report/results.h"

namespace invd {
namespace {

const std::string kScenario =
    std::string(INVD_SOURCE_DIR) + "/scenarios/smoke/smoke-arterial-lead-brake.yaml";

nlohmann::json withoutTiming(nlohmann::json j) {
  j.erase("timing");
  return j;
}

TEST(Simulator, StepwiseConstantVelocityEqualsTheLoop) {
  const LoadedScenario s = LoadedScenario::load(kScenario);
  nlohmann::json expected;
  {
    const ExtractedMap map = extractMap(*s.net);
    const LoopConfig loop;
    ConstantVelocityPlanner cv;
    const RunContext ctx{s.spec, *s.net, map, 0, loop};
    expected = scenarioResult(s.spec.name, 0, runScenario(ctx, cv));
    // What run-one adds to the result: the planner is not privileged; the scenario's classes.
    expected["privileged"] = false;
    expected["classes"] = scenarioClasses(s.spec, *s.net);
  }
  SimulatorOptions o;
  o.seed = 0;
  o.cameras = false;
  Simulator sim(s, o);
  ConstantVelocityPlanner cv;
  Observation obs = sim.reset();
  int steps = 0;
  StepOutcome out;
  do {
    out = sim.step(cv.plan(obs));
    obs = out.obs;
    ++steps;
    EXPECT_TRUE(out.planner_fault.empty());
  } while (!out.done);
  EXPECT_GT(steps, 2);
  EXPECT_EQ(withoutTiming(sim.result()).dump(2), withoutTiming(expected).dump(2));
  EXPECT_THROW(sim.scene(), std::logic_error);  // not privileged
}

TEST(Simulator, RefusedPlanIsAPlannerFaultAndAPrivilegedRunSaysSo) {
  SimulatorOptions o;
  o.cameras = false;
  o.privileged = true;
  Simulator sim(LoadedScenario::load(kScenario), o);
  sim.reset();
  EXPECT_NO_THROW(sim.scene());
  const StepOutcome out = sim.step(Plan{}, "");
  EXPECT_EQ(out.planner_fault, "the plan has no mode");
  EXPECT_EQ(out.ticks.size(), 5u);  // to the next planning time (0.5 s)
  while (!sim.done()) sim.step(Plan{}, "the planner raised");
  const nlohmann::json r = sim.result();
  EXPECT_GT(r["metrics"]["planner_faults"].get<int>(), 1);
  EXPECT_EQ(r["privileged"], true);
  EXPECT_EQ(r["camera_only"], false);
}

TEST(Simulator, OneStartedSimulatorPerProcess) {
  SimulatorOptions o;
  o.cameras = false;
  const LoadedScenario s = LoadedScenario::load(kScenario);
  Simulator a(s, o), b(s, o);
  a.reset();
  EXPECT_THROW(b.reset(), std::runtime_error);
  a.close();
  EXPECT_NO_THROW(b.reset());
}

}  // namespace
}  // namespace invd
