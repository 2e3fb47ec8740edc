#include "planner/invdriver/learned_planners.h"

#include "planner/invdriver/ego_mlp_planner.h"
#include "planner/invdriver/gt_planner.h"
#include "planner/invdriver/inference.h"

namespace invd {

std::unique_ptr<Planner> makeLearnedPlanner(const std::string& name,
                                            const PlannerOptions& options) {
  if (name == "ego-mlp") return std::make_unique<EgoMlpPlanner>(options.weights);
  if (name != "invdriver") return nullptr;
  InvDriverPlannerOptions o;
  o.threads = options.threads;
  auto planner = InvDriverPlanner::fromCheckpoint(options.weights, options.rig, o);
  if (groundTruthPerception(planner->config()))  // privileged: the loop hands it the Scene
    return std::make_unique<InvDriverGtPlanner>(std::move(planner));
  return planner;
}

}  // namespace invd
