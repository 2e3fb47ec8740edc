#include "planner/invdriver/learned_planners.h"

#include "planner/invdriver/ego_mlp_planner.h"
#include "planner/invdriver/inference.h"

namespace invd {

std::unique_ptr<Planner> makeLearnedPlanner(const std::string& name,
                                            const PlannerOptions& options) {
  if (name == "ego-mlp") return std::make_unique<EgoMlpPlanner>(options.weights);
  if (name != "invdriver") return nullptr;
  InvDriverPlannerOptions o;
  o.threads = options.threads;
  return InvDriverPlanner::fromCheckpoint(options.weights, options.rig, o);
}

}  // namespace invd
