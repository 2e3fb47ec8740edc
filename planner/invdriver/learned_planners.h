// The LibTorch planners by name (invdriver, ego-mlp), for PlannerOptions::learned of the
// planner factory (planner/planner_factory.h). Torch-free header.
#pragma once

#include <memory>
#include <string>

#include "planner/planner_factory.h"

namespace invd {

// invdriver: InVDriverPlanner::fromCheckpoint(weights, rig, threads); ego-mlp: EgoMlpPlanner.
// nullptr for other names; what loading the checkpoint throws passes through.
std::unique_ptr<Planner> makeLearnedPlanner(const std::string& name, const PlannerOptions& options);

}  // namespace invd
