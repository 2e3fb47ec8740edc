// Every YAML file InvDrive reads is loaded here, into plain structs with defaults: scenarios,
// suites and the closed-loop settings. Errors name the file, line and key (ConfigError).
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
  double timeout_factor = 20;  // a child may take this many times the scenario duration (wall)
  double min_timeout = 120;    // s
  ControllerConfig controller;
  VehicleLimits limits;
};

ScenarioSpec loadScenario(const std::string& path);
SuiteSpec loadSuite(const std::string& path);
// A scenario file or a suite file (a suite has a `scenarios:` key).
bool isSuiteFile(const std::string& path);
LoopConfig loadLoopConfig(const std::string& path);
// A YAML file as JSON (scalars typed: bool, integer, number, else string), for configs whose
// struct lives in a torch-free library with its own JSON reader (planner/configs/*.yaml).
nlohmann::json loadYamlAsJson(const std::string& path);

}  // namespace invd
