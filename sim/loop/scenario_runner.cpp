#include "sim/loop/scenario_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "planner/baselines.h"
#include "sim/collision/infractions.h"
#include "sim/loop/plan_check.h"
#include "sim/metrics/scenario_metrics.h"
#include "sim/traffic/traffic_sim.h"
#include "sim/world/frames.h"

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
  o.target = worldToEgo(scene.ego.pose, scene.target);
  return o;
}

// The planner's plan, with anything it throws turned into a PlannerError.
Plan callPlanner(Planner& planner, const Observation& obs, const Scene& scene) {
  try {
    return planner.plan(obs, scene);
  } catch (const std::exception& e) {
    throw PlannerError(planner.name() + " threw: " + e.what());
  } catch (...) {
    throw PlannerError(planner.name() + " threw a non-standard exception");
  }
}

// The outcome of every event of the scenario: those whose time came as the traffic layer
// recorded them, the rest skipped because the drive had ended.
std::vector<EventOutcome> accountEvents(const ScenarioSpec& spec, const TrafficSim& sim,
                                        const RunRecord& rec) {
  std::vector<EventOutcome> out = sim.eventOutcomes();
  std::vector<bool> seen(spec.events.size(), false);
  for (const EventOutcome& o : out) seen[o.index] = true;
  const double end = rec.ticks.empty() ? 0.0 : rec.ticks.back().time;
  for (size_t i = 0; i < spec.events.size(); ++i) {
    if (seen[i]) continue;
    EventOutcome o;
    o.index = i;
    o.type = spec.events[i].type;
    o.at = spec.events[i].at;
    o.time = end;
    char buf[96];
    std::snprintf(buf, sizeof buf, "the drive ended (%s) at %.1f s, before its time",
                  rec.ended_by.c_str(), end);
    o.reason = buf;
    out.push_back(o);
  }
  std::sort(out.begin(), out.end(),
            [](const EventOutcome& a, const EventOutcome& b) { return a.index < b.index; });
  return out;
}

}  // namespace

RunRecord runClosedLoop(const RunContext& ctx, Planner& planner, const TickObserver& observer) {
  RunRecord rec;
  runClosedLoop(ctx, planner, rec, observer);
  return rec;
}

void runClosedLoop(const RunContext& ctx, Planner& planner, RunRecord& rec,
                   const TickObserver& observer) {
  TrafficOptions opts;
  opts.step = ctx.loop.step;
  opts.sumo_drives_ego = planner.sumoDrivesEgo();
  opts.scene_map = ctx.scene_map;
  TrafficSim sim(ctx.spec, ctx.net, ctx.map, ctx.seed, opts);
  InfractionChecker checker(ctx.map.drivable,
                            routeCorridor(ctx.net, ctx.map.drivable, sim.route().path.edges),
                            ctx.loop.corridor_tolerance);
  PlanTracker tracker(ctx.loop.controller, sim.scene().ego_geometry.wheelbase);

  rec = RunRecord{};
  rec.dt = ctx.loop.step;
  rec.duration = ctx.spec.duration;
  const double start_rear = sim.scene().route_progress;
  const double start_front = sim.egoFrontProgress();
  rec.route_length = std::max(0.0, sim.route().path.length() - start_front);

  Plan plan;
  Pose2 plan_pose;
  bool have_plan = false;
  double next_plan = 0, outside_corridor = 0, standing = 0;
  rec.ended_by = "duration";
  const int ticks = int(std::lround(ctx.spec.duration / ctx.loop.step));
  try {
    for (int tick = 0; tick < ticks; ++tick) {
      const Scene& now = sim.scene();
      const double front_before = sim.egoFrontProgress();
      bool alive;
      if (planner.sumoDrivesEgo()) {
        alive = sim.step(nullptr);
      } else {
        if (now.time + 1e-9 >= next_plan) {
          const auto t0 = std::chrono::steady_clock::now();
          std::string fault;
          try {
            plan = callPlanner(planner, observe(now, ctx, planner), now);
            fault = planFault(plan);
          } catch (const PlannerError& e) {
            fault = e.what();
          }
          if (!fault.empty()) {
            if (rec.planner_faults++ == 0)
              rec.first_fault = "t=" + std::to_string(now.time) + " s: " + fault;
            plan = brakePlan(now, ctx.loop.fault_decel);
          }
          const auto t1 = std::chrono::steady_clock::now();
          rec.planner_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
          tracker.setPlan(plan, now.ego, now.time);
          plan_pose = now.ego.pose;
          have_plan = true;
          next_plan = now.time + ctx.loop.replan_period;
        }
        const Control c = tracker.control(now.ego, now.time, ctx.loop.step);
        const EgoState next =
            stepBicycle(now.ego, c, ctx.loop.step, now.ego_geometry.wheelbase, ctx.loop.limits);
        alive = sim.step(&next);
      }
      const Scene& scene = sim.scene();
      const double front_after = sim.egoFrontProgress();
      const double remaining = sim.route().path.length() - front_after;
      if (!alive) {  // SUMO let the expert arrive at the end of its route
        if (remaining >= 5.0 + scene.ego.speed * ctx.loop.step)
          throw std::runtime_error("SUMO removed the ego " + std::to_string(remaining) +
                                   " m before its route end");
        rec.route_completed = true;
        rec.ended_by = "route_end";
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
      outside_corridor = t.in_corridor ? 0.0 : outside_corridor + ctx.loop.step;
      standing = t.speed < ctx.loop.blocked_speed ? standing + ctx.loop.step : 0.0;
      if (remaining < 1.0 + scene.ego.speed * ctx.loop.step) {  // the next step would overshoot
        rec.route_completed = true;
        rec.ended_by = "route_end";
        break;
      }
      if (!t.new_collisions.empty() && ctx.loop.on_collision == "end") {
        rec.ended_by = "collision";
        break;
      }
      if (outside_corridor > ctx.loop.route_deviation_time + 1e-9) {
        rec.ended_by = "route_deviation";
        break;
      }
      if (standing > ctx.loop.blocked_time + 1e-9) {
        rec.ended_by = "blocked";
        break;
      }
    }
  } catch (...) {
    rec.ended_by = "error";
    rec.events = accountEvents(ctx.spec, sim, rec);
    throw;
  }
  rec.events = accountEvents(ctx.spec, sim, rec);
}

ScenarioRun runScenario(const RunContext& ctx, Planner& planner, const TickObserver& observer) {
  ScenarioRun run;
  try {
    double expert_progress = -1;
    if (!planner.sumoDrivesEgo()) {
      SumoExpertPlanner expert;
      const RunRecord ref = runClosedLoop(ctx, expert);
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
