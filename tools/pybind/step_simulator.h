// A scenario driven step by step from outside (the Python API): reset() gives the first
// observation, step(plan) follows a plan up to the next planning time, result() scores the drive
// exactly as `invdrive run-one` does (the same LoopStepper, expert reference and result JSON).
#pragma once

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "render/scene_renderer.h"
#include "sim/loop/config.h"
#include "sim/loop/scenario_runner.h"
#include "sim/traffic/map_extraction.h"

namespace invd {

class LoopStepper;

// A scenario file loaded and checked against its network (which it keeps).
struct LoadedScenario {
  std::string path;
  ScenarioSpec spec;
  std::shared_ptr<const RoadNetwork> net;
  // Throws ConfigError / std::runtime_error on bad input, as `invdrive check` reports it.
  static LoadedScenario load(const std::string& path);
};

struct SimulatorOptions {
  int seed = -1;  // < 0: the scenario's own
  bool cameras = true;
  bool privileged = false;  // scene() allowed; the result says so
  int width = CameraRig::kDefaultWidth, height = CameraRig::kDefaultHeight;
  LoopConfig loop;
};

struct StepOutcome {
  Observation obs;
  bool done = false;
  std::vector<TickRecord> ticks;  // the ticks this step drove
  std::string planner_fault;      // why the plan was refused ("" when it was followed)
};

class Simulator {
 public:
  Simulator(const LoadedScenario& scenario, const SimulatorOptions& options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Starts the drive again (the first call also runs the sumo-expert reference); libsumo holds
  // one simulation per process, so only one Simulator may be started at a time.
  Observation reset();
  // Follows `plan` (a non-empty `fault`: the planner failed to make one, a planner fault) until
  // the next planning time or the end of the drive. A SUMO failure ends the drive as an error.
  StepOutcome step(const Plan& plan, const std::string& fault = "");
  bool done() const;
  // The scenario's result JSON as run-one writes it (plus "privileged" marks); after the end.
  nlohmann::json result() const;
  // The ground-truth scene: only with options.privileged (std::logic_error otherwise).
  const Scene& scene() const;
  const CameraRig& rig() const { return rig_; }
  const ScenarioSpec& spec() const { return scenario_.spec; }
  int seed() const { return seed_; }
  // Stops the running simulation, so that another Simulator may start.
  void close();

 private:
  Observation observe() const;
  void finishDrive(bool error);

  LoadedScenario scenario_;
  SimulatorOptions options_;
  int seed_;
  ExtractedMap map_;
  std::unique_ptr<SceneRenderer> renderer_;
  CameraRig rig_;
  std::unique_ptr<RunContext> ctx_;
  double expert_progress_ = -1;
  bool expert_done_ = false, ended_ = false;
  ScenarioRun run_;
  std::unique_ptr<LoopStepper> stepper_;
  std::chrono::steady_clock::time_point handed_out_;  // when the last observation left
};

}  // namespace invd
