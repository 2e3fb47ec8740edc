#include "sim/loop/scenario_runner.h"

#include <chrono>

#include "planner/planner_factory.h"
#include "sim/loop/loop_stepper.h"
#include "sim/metrics/scenario_metrics.h"

namespace invd {
namespace {

// The planner's plan, with anything it throws turned into a PlannerError.
Plan callPlanner(Planner& planner, const Observation& obs, const Scene& scene) {
  try {
    return planFrom(planner, obs, scene);
  } catch (const std::exception& e) {
    throw PlannerError(planner.name() + " threw: " + e.what());
  } catch (...) {
    throw PlannerError(planner.name() + " threw a non-standard exception");
  }
}

}  // namespace

RunRecord runClosedLoop(const RunContext& ctx, Planner& planner, const TickObserver& observer) {
  RunRecord rec;
  runClosedLoop(ctx, planner, rec, observer);
  return rec;
}

void runClosedLoop(const RunContext& ctx, Planner& planner, RunRecord& rec,
                   const TickObserver& observer) {
  if (planner.needsImages() && !ctx.cameras)
    throw std::runtime_error(planner.name() + " needs camera images");
  RunContext run_ctx = ctx;  // a planner on ground-truth perception reads Scene::map
  run_ctx.scene_map = ctx.scene_map || planner.needsSceneMap();
  LoopStepper loop(run_ctx, planner.sumoDrivesEgo(), rec);
  try {
    while (!loop.done()) {
      if (loop.wantsPlan()) {
        const auto t0 = std::chrono::steady_clock::now();
        Plan plan;
        std::string fault;
        const Observation obs = loop.observe(planner.needsImages());
        const auto t_plan = std::chrono::steady_clock::now();
        try {
          plan = callPlanner(planner, obs, loop.scene());
        } catch (const PlannerError& e) {
          fault = e.what();
        }
        const auto t1 = std::chrono::steady_clock::now();
        rec.stage_ms.planner += std::chrono::duration<double, std::milli>(t1 - t_plan).count();
        loop.setPlan(plan, fault, std::chrono::duration<double, std::milli>(t1 - t0).count());
      }
      loop.tick(observer);
    }
  } catch (...) {
    loop.finish(true);
    throw;
  }
  loop.finish();
}

ScenarioRun runScenario(const RunContext& ctx, Planner& planner, const TickObserver& observer) {
  ScenarioRun run;
  try {
    double expert_progress = -1;
    if (!planner.sumoDrivesEgo()) {
      const auto expert = makePlanner("sumo-expert");
      const RunRecord ref = runClosedLoop(ctx, *expert);
      expert_progress = computeMetrics(ref).progress_m;
    }
    runClosedLoop(ctx, planner, run.record, observer);
    run.record.expert_progress =
        planner.sumoDrivesEgo() ? computeMetrics(run.record).progress_m : expert_progress;
  } catch (const PlannerError& e) {
    run.status = "error";
    run.error_kind = "planner";
    run.error = e.what();
  } catch (const std::exception& e) {
    run.status = "error";
    run.error_kind = "simulator";
    run.error = e.what();
  }
  return run;
}

}  // namespace invd
