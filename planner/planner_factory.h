// The factory that builds every planner by name: the baselines itself, the LibTorch planners
// and any other kind (python:MODULE:CALLABLE) through makers its caller passes in the options.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/planner.h"
#include "sim/world/camera_rig.h"

namespace invd {

struct PlannerOptions;
// Builds the planner of that name, or returns nullptr when the name is not one of its own.
using PlannerMaker =
    std::function<std::unique_ptr<Planner>(const std::string& name, const PlannerOptions&)>;

struct PlannerOptions {
  std::string weights;                    // checkpoint of a learned planner (python: argument)
  CameraRig rig = CameraRig::nuscenes();  // the cameras an image planner reads
  int threads = 2;                        // of a learned planner
  // invdriver and ego-mlp: makeLearnedPlanner (planner/invdriver/learned_planners.h) where
  // LibTorch is linked. Empty (the simulator alone, INVD_SIM_ONLY): they are refused.
  PlannerMaker learned;
  // Names the factory does not know (tools/python_planner.h: python:MODULE:CALLABLE).
  PlannerMaker extension;
};

// The names it knows: sumo-expert, idm, constant-velocity, invdriver, ego-mlp.
std::vector<std::string> plannerNames();
// invdriver, ego-mlp: the planners that need LibTorch and --weights.
bool isLearnedPlanner(const std::string& name);
// Throws std::invalid_argument naming the problem: an unknown name, a learned planner without
// weights or in a program without LibTorch. What a maker throws passes through.
std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerOptions& options = {});

}  // namespace invd
