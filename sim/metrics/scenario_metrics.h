// Every closed-loop figure of METRICS.md for one scenario run, computed from its RunRecord.
// Definitions where METRICS.md leaves a choice are documented at each field.
#pragma once

#include <limits>

#include "sim/metrics/records.h"

namespace invd {

constexpr double kTtcHorizon = 3.0;           // s; min_ttc is capped here ("no conflict in 3 s")
constexpr double kTtcBound = 0.95;            // s, nuPlan's time_to_collision_within_bound
constexpr double kProgressThreshold = 2.0;    // m, nuPlan's score_progress_threshold
constexpr double kMakingProgressRatio = 0.2;  // nuPlan's ego_is_making_progress
constexpr double kMaxOverspeed = 2.23;        // m/s, nuPlan's speed_limit_compliance
constexpr double kOscillationMinAccel = 0.5;  // m/s^2
constexpr double kWrongWayFull = 2.0;         // m in 1 s, nuPlan's driving_direction_compliance
constexpr double kWrongWayHalf = 6.0;         // m in 1 s

struct ScenarioMetrics {
  int collisions = 0;             // distinct events (each new_collisions entry)
  int collisions_vehicle = 0;     // car, truck, bus, motorcycle
  int collisions_pedestrian = 0;  // pedestrian and bicycle (isVulnerable)
  int at_fault_collisions = 0;
  int off_road = 0;               // 1 if any tick is off road
  double off_road_fraction = 0;   // off-road ticks / ticks
  int off_road_events = 0;        // entries into off road (a run starting off road counts one)
  int red_light = 0;              // ticks with red_light_crossed
  int wrong_way = 0;              // entries into wrong-way driving
  double wrong_way_m = 0;         // rear-axle distance driven the wrong way
  double wrong_way_1s_max_m = 0;  // the most of it within any 1 s window (nuPlan's direction rule)
  int events_skipped = 0;         // scripted events that could not apply
  int planner_faults = 0;         // planning calls refused (invalid plan or a throw)
  double planner_fault_rate = 0;  // planner_faults / planning calls (0 without any call)
  // Credited route progress, m: each tick adds how far it moved the high-water mark of
  // route_progress, but only while the ego is in the route corridor, on road and not driving
  // the wrong way (CARLA leaderboard 2.0); a completed route credits its last metres as well.
  // Feed the sumo-expert run's value back as RunRecord::expert_progress.
  double progress_m = 0;
  // progress_m / (route_length - route_progress[0]) in [0, 1].
  double route_completion = 0;
  // nuPlan: min(1, max(ego, 2 m) / max(expert, 2 m)); NaN when expert_progress < 0 (unknown).
  double progress_ratio = std::numeric_limits<double>::quiet_NaN();
  double min_ttc = kTtcHorizon;  // min over ticks, capped at the 3 s horizon
  double comfort = 1;            // fraction of ticks within every nuPlan comfort bound
  double oscillation = 0;        // lateral-accel sign changes per 10 s (|a_lat| > 0.5 only)
  double speed_compliance = 1;   // nuPlan's speed_limit_compliance, a cls term
  double driving_score = 0;
  double cls = 0;
  int success = 0;        // 0/1
  double distance_m = 0;  // sum of rear-axle displacements
  double planner_ms_mean = std::numeric_limits<double>::quiet_NaN();  // NaN: no planning call
  double planner_ms_p95 = std::numeric_limits<double>::quiet_NaN();   // linear interpolation
};

// Driven time used for rates and speed compliance: ticks * dt.
ScenarioMetrics computeMetrics(const RunRecord& run);

// CARLA leaderboard 2.0 penalties: 0.5 per pedestrian/cyclist collision, 0.6 per vehicle
// collision, 0.7 per red light, 0.7 once if the route was not completed. Off-road and
// wrong-way driving are not penalties: their distance is left out of route_completion.
double drivingScore(const ScenarioMetrics& m, bool route_completed);

// nuPlan-style: [0 collisions: 1, only non-at-fault: 0.5, any at-fault: 0] x [on road] x
// [driving direction: wrong_way_1s_max_m < 2 m: 1, < 6 m: 0.5, else 0] x [progress >= 0.2] x (5
// progress + 5 [min_ttc >= 0.95] + 4 speed_compliance + 2 comfortable)/16, progress =
// progress_ratio, or route_completion where it is unknown; comfortable is nuPlan's binary
// ego_is_comfortable: 1 only if every tick is within bounds (comfort == 1).
double closedLoopScore(const ScenarioMetrics& m);

}  // namespace invd
