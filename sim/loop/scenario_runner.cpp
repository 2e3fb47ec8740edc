#include "sim/loop/scenario_runner.h"

#include <chrono>

#include "planner/baselines.h"
#include "sim/collision/infractions.h"
#include "sim/traffic/traffic_sim.h"

namespace invd {
namespace {

Observation observe(const Scene& scene, const RunContext& ctx, const Planner& planner) {
  Observation o;
  if (planner.needsImages()) {
    if (!ctx.cameras) throw std::runtime_error(planner.name() + " needs camera images");
    o.images = ctx.cameras(scene);
  }
  o.time = scene.time;
  o.speed = scene.ego.speed;
  o.accel = scene.ego.accel;
  o.yaw_rate = scene.ego.yaw_rate;
  o.command = scene.command;
  return o;
}

}  // namespace

RunRecord runClosedLoop(const RunContext& ctx, Planner& planner, const TickObserver& observer) {
  TrafficOptions opts;
  opts.step = ctx.loop.step;
  opts.sumo_drives_ego = planner.sumoDrivesEgo();
  opts.scene_map = ctx.scene_map;
  TrafficSim sim(ctx.spec, ctx.net, ctx.map, ctx.seed, opts);
  InfractionChecker checker(ctx.map.drivable);
  PlanTracker tracker(ctx.loop.controller, sim.scene().ego_geometry.wheelbase);

  RunRecord rec;
  rec.dt = ctx.loop.step;
  rec.duration = ctx.spec.duration;
  const double start_rear = sim.scene().route_progress;
  const double start_front = sim.egoFrontProgress();
  rec.route_length = std::max(0.0, sim.route().path.length() - start_front);

  Plan plan;
  Pose2 plan_pose;
  bool have_plan = false;
  double next_plan = 0;
  const int ticks = int(std::lround(ctx.spec.duration / ctx.loop.step));
  for (int tick = 0; tick < ticks; ++tick) {
    const Scene& now = sim.scene();
    const double front_before = sim.egoFrontProgress();
    bool alive;
    if (planner.sumoDrivesEgo()) {
      alive = sim.step(nullptr);
    } else {
      if (now.time + 1e-9 >= next_plan) {
        const auto t0 = std::chrono::steady_clock::now();
        plan = planner.plan(observe(now, ctx, planner), now);
        const auto t1 = std::chrono::steady_clock::now();
        rec.planner_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        tracker.setPlan(plan, now.ego, now.time);
        plan_pose = now.ego.pose;
        have_plan = true;
        next_plan = now.time + ctx.loop.replan_period;
      }
      const Control c = tracker.control(now.ego, now.time, ctx.loop.step);
      const EgoState next = stepBicycle(now.ego, c, ctx.loop.step,
                                        now.ego_geometry.wheelbase, ctx.loop.limits);
      alive = sim.step(&next);
    }
    const Scene& scene = sim.scene();
    const double front_after = sim.egoFrontProgress();
    const double remaining = sim.route().path.length() - front_after;
    if (!alive) {  // SUMO let the expert arrive at the end of its route
      rec.route_completed = remaining < 5.0 + scene.ego.speed * ctx.loop.step;
      break;
    }
    TickRecord t;
    t.time = scene.time;
    t.ego_pose = scene.ego.pose;
    t.speed = scene.ego.speed;
    t.route_progress = scene.route_progress - start_rear;
    t.speed_limit = scene.speed_limit;
    checker.check(scene, front_before, front_after, t);
    rec.ticks.push_back(t);
    if (observer)
      observer({scene, have_plan ? &plan : nullptr, have_plan ? &plan_pose : nullptr,
                rec.planner_ms.empty() ? 0.0 : rec.planner_ms.back(), rec.ticks.back()});
    if (remaining < 1.0 + scene.ego.speed * ctx.loop.step) {  // the next step would overshoot
      rec.route_completed = true;
      break;
    }
  }
  return rec;
}

ScenarioRun runScenario(const RunContext& ctx, Planner& planner, const TickObserver& observer) {
  ScenarioRun run;
  try {
    double expert_progress = -1;
    if (!planner.sumoDrivesEgo()) {
      SumoExpertPlanner expert;
      const RunRecord ref = runClosedLoop(ctx, expert);
      expert_progress = ref.ticks.empty() ? 0.0 : ref.ticks.back().route_progress;
      if (ref.route_completed) expert_progress = ref.route_length;
    }
    run.record = runClosedLoop(ctx, planner, observer);
    run.record.expert_progress =
        planner.sumoDrivesEgo()
            ? (run.record.route_completed ? run.record.route_length
                                          : (run.record.ticks.empty()
                                                 ? 0.0 : run.record.ticks.back().route_progress))
            : expert_progress;
  } catch (const std::exception& e) {
    run.status = "error";
    run.error = e.what();
  }
  return run;
}

}  // namespace invd
