// Every YAML file InvDrive reads is loaded through here, into plain structs with defaults:
// scenarios, suites, the closed-loop settings and the DAgger recipe (one loader per file:
// scenario_config.cpp, suite_config.cpp, loop_config.cpp, dagger_config.cpp, yaml_json.cpp, on
// yaml_reader.h). Errors name the file, line and key (ConfigError).
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/loop/vehicle_model.h"
#include "sim/traffic/scenario.h"

namespace invd {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SuiteSpec {
  std::string name;
  std::string file;
  std::vector<std::string> scenario_files;  // resolved, sorted within each glob
  std::vector<int> seeds;                   // empty: each scenario's own seed
};

struct LoopConfig {
  double step = 0.1;           // s
  double replan_period = 0.5;  // s
  // The first collision with a vehicle or pedestrian ends the drive (end), or the ego drives on
  // through it as before this rule (continue; SUMO's agents do not react to the contact).
  std::string on_collision = "end";
  double route_deviation_time = 2.0;  // s outside the route corridor that end the drive
  double corridor_tolerance = 1.0;    // m the ego box centre may lie outside a corridor lane
  double blocked_time = 60.0;         // s below blocked_speed that end the drive (blocked)
  double blocked_speed = 0.1;         // m/s
  double fault_decel = 4.0;           // m/s^2: braking along the lane after a planner fault
  double timeout_factor = 20;  // a child may take this many times the scenario duration (wall)
  double min_timeout = 120;    // s
  ControllerConfig controller;
  VehicleLimits limits;
};

// The recipe of `invdrive dagger`: per round, collect on-policy data on `collect_suite` with the
// last weights driving (the teacher's plan executed with probability beta, which decays per
// round), aggregate it with the expert data and every earlier round, fine-tune from the last
// weights, and score the new weights in closed loop on `eval_suite`. Paths are relative to the
// YAML file.
struct DaggerConfig {
  std::string file;
  std::string model_config;     // InVDriver config YAML (planner/configs/cpu.yaml)
  std::string initial_weights;  // round 0 drives with these
  std::string expert_data;      // expert shards aggregated into every round (may be empty)
  std::string validation_data;  // validation split for fine-tuning (may be empty)
  std::string collect_suite;
  std::string eval_suite;
  std::string teacher = "idm";
  double beta = 0.5;        // round 0
  double beta_decay = 0.5;  // beta of round r = beta * beta_decay^r
  double perturb = 0.05;    // perturbation probability per planning call while collecting
  int steps = 2000;         // fine-tuning steps per round
  int batch = 2;
  double lr = 1e-4;
  int warmup = 50;
  int workers = 2;
  int threads = 1;  // torch threads per worker
  // Copies per epoch of the aggregate's turn samples, braking labels and stopping labels in the
  // fine-tuning (train --oversample-turns / --oversample-braking / --oversample-stopping); 1: none.
  int oversample_turns = 1;
  int oversample_braking = 1;
  int oversample_stopping = 1;
  // Camera models: fine-tune the decoders, motion and planning on the aggregate's cached BEV
  // features (invdrive cache-features with the round's starting weights, then train
  // --bev-cache), the trunk frozen, so that every round's cache comes from the same trunk.
  bool bev_cache = false;
};

ScenarioSpec loadScenario(const std::string& path);
DaggerConfig loadDaggerConfig(const std::string& path);
SuiteSpec loadSuite(const std::string& path);
// A scenario file or a suite file (a suite has a `scenarios:` key).
bool isSuiteFile(const std::string& path);
LoopConfig loadLoopConfig(const std::string& path);
// Every key of a LoopConfig as loadLoopConfig reads it (numbers exact): what a suite's parent
// hands its children, so that each runs with the settings the parent checked.
std::string toYaml(const LoopConfig& config);
// A YAML file as JSON (scalars typed: bool, integer, number, else string), for configs whose
// struct lives in a torch-free library with its own JSON reader (planner/configs/*.yaml).
nlohmann::json loadYamlAsJson(const std::string& path);

}  // namespace invd
