// One closed-loop drive a tick at a time: the planning calls, controller, bicycle model, SUMO
// step, infraction checks and ended_by rules that runClosedLoop and the Python Simulator share.
#pragma once

#include <memory>
#include <string>

#include "sim/collision/infractions.h"
#include "sim/loop/scenario_runner.h"
#include "sim/loop/vehicle_model.h"
#include "sim/traffic/traffic_sim.h"

namespace invd {

class LoopStepper {
 public:
  // Starts SUMO (one simulation per process) and fills the start of `rec`, which must outlive
  // the stepper; with sumo_drives_ego no plan is asked for.
  LoopStepper(const RunContext& ctx, bool sumo_drives_ego, RunRecord& rec);

  const Scene& scene() const { return sim_.scene(); }
  // The planner's input at the current scene (images only when asked: throws without cameras).
  Observation observe(bool images) const;
  bool done() const { return done_; }
  // The replan time has come: setPlan must be called before the next tick.
  bool wantsPlan() const;
  // Hands over the plan made at the current scene. A non-empty `fault` (the planner threw) or a
  // plan that planFault refuses is a planner fault, replaced by brakePlan. Returns the fault.
  std::string setPlan(const Plan& plan, std::string fault, double planner_ms);
  // One tick (throws std::runtime_error on SUMO failure); the observer sees it.
  void tick(const TickObserver& observer = {});
  // Accounts for every scripted event; `error`: the drive ended by an exception.
  void finish(bool error = false);
  const Plan* plan() const { return have_plan_ ? &plan_ : nullptr; }

 private:
  const RunContext& ctx_;
  bool sumo_drives_ego_;
  RunRecord& rec_;
  TrafficSim sim_;
  InfractionChecker checker_;
  PlanTracker tracker_;
  double start_rear_ = 0;
  Plan plan_;
  Pose2 plan_pose_;
  bool have_plan_ = false, planned_now_ = false, done_ = false;
  double next_plan_ = 0, outside_corridor_ = 0, standing_ = 0;
  int tick_ = 0, ticks_ = 0;
};

}  // namespace invd
