#include "sim/loop/loop_stepper.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim/loop/plan_check.h"
#include "sim/world/frames.h"
#include "sim/world/route_ahead.h"

namespace invd {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

TrafficOptions trafficOptions(const RunContext& ctx, bool sumo_drives_ego) {
  TrafficOptions opts;
  opts.step = ctx.loop.step;
  opts.sumo_drives_ego = sumo_drives_ego;
  opts.scene_map = ctx.scene_map;
  return opts;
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

LoopStepper::LoopStepper(const RunContext& ctx, bool sumo_drives_ego, RunRecord& rec)
    : ctx_(ctx),
      sumo_drives_ego_(sumo_drives_ego),
      rec_(rec),
      sim_(ctx.spec, ctx.net, ctx.map, ctx.seed, trafficOptions(ctx, sumo_drives_ego)),
      checker_(ctx.map.drivable, routeCorridor(ctx.net, ctx.map.drivable, sim_.route().path.edges),
               ctx.loop.corridor_tolerance),
      tracker_(ctx.loop.controller, sim_.scene().ego_geometry.wheelbase) {
  rec_ = RunRecord{};
  rec_.dt = ctx.loop.step;
  rec_.duration = ctx.spec.duration;
  start_rear_ = sim_.scene().route_progress;
  const double start_front = sim_.egoFrontProgress();
  rec_.route_length = std::max(0.0, sim_.route().path.length() - start_front);
  rec_.ended_by = "duration";
  ticks_ = int(std::lround(ctx.spec.duration / ctx.loop.step));
  done_ = ticks_ <= 0;
}

Observation LoopStepper::observe(bool images) const {
  const Scene& scene = sim_.scene();
  Observation o;
  if (images) {
    if (!ctx_.cameras) throw std::runtime_error("the planner needs camera images");
    const auto t0 = Clock::now();
    o.images = ctx_.cameras(scene);
    rec_.stage_ms.render += msSince(t0);
  }
  o.time = scene.time;
  o.speed = scene.ego.speed;
  o.accel = scene.ego.accel;
  o.yaw_rate = scene.ego.yaw_rate;
  o.command = scene.command;
  o.target = worldToEgo(scene.ego.pose, scene.target);
  o.route = routeAhead(scene);
  return o;
}

bool LoopStepper::wantsPlan() const {
  return !done_ && !sumo_drives_ego_ && !planned_now_ && sim_.scene().time + 1e-9 >= next_plan_;
}

std::string LoopStepper::setPlan(const Plan& plan, std::string fault, double planner_ms) {
  const Scene& now = sim_.scene();
  plan_ = plan;
  if (fault.empty()) fault = planFault(plan_);
  if (!fault.empty()) {
    if (rec_.planner_faults++ == 0)
      rec_.first_fault = "t=" + std::to_string(now.time) + " s: " + fault;
    plan_ = brakePlan(now, ctx_.loop.fault_decel);
  }
  rec_.planner_ms.push_back(planner_ms);
  tracker_.setPlan(plan_, now.ego, now.time);
  plan_pose_ = now.ego.pose;
  have_plan_ = planned_now_ = true;
  next_plan_ = now.time + ctx_.loop.replan_period;
  return fault;
}

void LoopStepper::tick(const TickObserver& observer) {
  if (done_) throw std::logic_error("the drive has ended");
  if (wantsPlan()) throw std::logic_error("the loop needs a plan before this tick");
  const LoopConfig& loop = ctx_.loop;
  const Scene& now = sim_.scene();
  const double front_before = sim_.egoFrontProgress();
  bool alive;
  ++tick_;
  planned_now_ = false;
  auto t0 = Clock::now();
  if (sumo_drives_ego_) {
    alive = sim_.step(nullptr);
  } else {
    const Control c = tracker_.control(now.ego, now.time, loop.step);
    const EgoState next =
        stepBicycle(now.ego, c, loop.step, now.ego_geometry.wheelbase, loop.limits);
    rec_.stage_ms.control += msSince(t0);
    t0 = Clock::now();
    alive = sim_.step(&next);
  }
  rec_.stage_ms.sumo += msSince(t0);
  const Scene& scene = sim_.scene();
  const double front_after = sim_.egoFrontProgress();
  const double remaining = sim_.route().path.length() - front_after;
  if (!alive) {  // SUMO let the expert arrive at the end of its route
    if (remaining >= 5.0 + scene.ego.speed * loop.step)
      throw std::runtime_error("SUMO removed the ego " + std::to_string(remaining) +
                               " m before its route end");
    rec_.route_completed = true;
    rec_.ended_by = "route_end";
    done_ = true;
    return;
  }
  TickRecord t;
  t.time = scene.time;
  t.ego_pose = scene.ego.pose;
  t.speed = scene.ego.speed;
  t.route_progress = scene.route_progress - start_rear_;
  t.speed_limit = scene.speed_limit;
  t0 = Clock::now();
  checker_.check(scene, front_before, front_after, t);
  rec_.stage_ms.collision += msSince(t0);
  rec_.ticks.push_back(t);
  if (observer)
    observer({scene, plan(), have_plan_ ? &plan_pose_ : nullptr,
              rec_.planner_ms.empty() ? 0.0 : rec_.planner_ms.back(), rec_.ticks.back()});
  outside_corridor_ = t.in_corridor ? 0.0 : outside_corridor_ + loop.step;
  standing_ = t.speed < loop.blocked_speed ? standing_ + loop.step : 0.0;
  done_ = true;
  if (remaining < 1.0 + scene.ego.speed * loop.step) {  // the next step would overshoot
    rec_.route_completed = true;
    rec_.ended_by = "route_end";
  } else if (!t.new_collisions.empty() && loop.on_collision == "end") {
    rec_.ended_by = "collision";
  } else if (outside_corridor_ > loop.route_deviation_time + 1e-9) {
    rec_.ended_by = "route_deviation";
  } else if (standing_ > loop.blocked_time + 1e-9) {
    rec_.ended_by = "blocked";
  } else {
    done_ = tick_ >= ticks_;
  }
}

void LoopStepper::finish(bool error) {
  if (error) {
    rec_.ended_by = "error";
    done_ = true;
  }
  rec_.events = accountEvents(ctx_.spec, sim_, rec_);
}

}  // namespace invd
