// A scenario run's record: its ticks (sim/world/tick_record.h) and what the run adds at its
// end; the input of every closed-loop figure in METRICS.md.
#pragma once

#include <string>
#include <vector>

#include "sim/world/tick_record.h"
#include "sim/world/types.h"

namespace invd {

// Wall time spent in each stage of the closed loop over a run, ms (`invdrive bench loop`; not
// written to results files).
struct LoopStageTimes {
  double sumo = 0;       // SUMO steps (traffic and the ego's move)
  double render = 0;     // the six camera views for the planner
  double planner = 0;    // planning calls, without the rendering
  double control = 0;    // plan tracker and bicycle model
  double collision = 0;  // collision and infraction checks
};

struct RunRecord {
  std::vector<TickRecord> ticks;
  double dt = 0.1;
  double duration = 0;          // scenario duration limit, s
  double route_length = 0;      // m
  double expert_progress = -1;  // m reached by sumo-expert on this scenario and seed; < 0 unknown
  bool route_completed = false;
  // route_end, duration, collision, route_deviation, blocked or error (METRICS.md ended_by).
  std::string ended_by = "duration";
  std::vector<EventOutcome> events;  // every scripted event: applied or skipped, and why
  std::vector<double> planner_ms;    // wall time of each planning call
  // Planning calls whose plan was invalid or that threw (the ego then brakes along its lane).
  int planner_faults = 0;
  std::string first_fault;  // why the first faulty call was refused
  LoopStageTimes stage_ms;
};

}  // namespace invd
