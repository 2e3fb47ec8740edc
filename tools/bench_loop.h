// `invdrive bench loop`: the closed loop's own speed with six-camera rendering and InVDriver, on
// a fixed set of default scenarios, replanning every 0.5 s and every 0.1 s tick, and where a
// tick's time goes (SUMO, render, planner, control, collision, metrics).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace invd {

struct LoopBenchOptions {
  std::string root;          // the source tree (scenarios/, planner/)
  std::string weights;       // InVDriver checkpoint; empty: planner/weights/invdriver-masked.pt
  int threads = 2;           // torch threads (one worker)
  double max_duration = 30;  // s simulated per scenario at most
  // Default scenarios, relative to scenarios/.
  std::vector<std::string> scenarios = {
      "urban/intersection4-left-signalized.yaml", "urban/town_grid-dense-straight.yaml",
      "events/arterial-lead-brake.yaml", "events/ped_street-crossing-signalized.yaml"};
};

struct LoopBenchCase {
  double replan_period = 0;
  double sim_s = 0, wall_s = 0;
  int ticks = 0, plans = 0, scenarios = 0;
  // Driving scores summed over the scenarios, so that a planner that cannot drive shows. These
  // drives go on through collisions, so the score is not the suite's.
  double driving_score_sum = 0;
  // ms per tick: sumo, render, planner, control, collision, metrics, other (the rest of the wall
  // time: loop bookkeeping, setting up each scenario's SUMO and renderer).
  double sumo = 0, render = 0, planner = 0, control = 0, collision = 0, metrics = 0, other = 0;
  double realtimeFactor() const { return wall_s > 0 ? sim_s / wall_s : 0; }
};

// Runs every scenario at seed 0 in this process, once per replan period (0.5 s, then 0.1 s),
// collisions not ending the drive, so that each covers min(duration, max_duration) s.
std::vector<LoopBenchCase> benchLoop(const LoopBenchOptions& options);

nlohmann::json toJson(const std::vector<LoopBenchCase>& cases, const LoopBenchOptions& options);
std::string loopBenchMarkdown(const std::vector<LoopBenchCase>& cases);

}  // namespace invd
