#include "planner/planner_factory.h"

#include <stdexcept>

#include "planner/baselines.h"

namespace invd {

std::vector<std::string> plannerNames() {
  return {"sumo-expert", "idm", "constant-velocity", "invdriver", "ego-mlp"};
}

bool isLearnedPlanner(const std::string& name) { return name == "invdriver" || name == "ego-mlp"; }

std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerOptions& options) {
  if (name == "sumo-expert") return std::make_unique<SumoExpertPlanner>();
  if (name == "idm") return std::make_unique<IdmPlanner>();
  if (name == "constant-velocity") return std::make_unique<ConstantVelocityPlanner>();
  if (isLearnedPlanner(name)) {
    if (options.weights.empty())
      throw std::invalid_argument("--planner " + name + " needs --weights CHECKPOINT");
    if (!options.learned)
      throw std::invalid_argument("--planner " + name +
                                  ": this program is built without LibTorch (INVD_SIM_ONLY), "
                                  "so it has no learned planners");
    if (auto p = options.learned(name, options)) return p;
    throw std::invalid_argument("--planner " + name +
                                ": the learned-planner maker does not know it");
  }
  if (options.extension)
    if (auto p = options.extension(name, options)) return p;
  throw std::invalid_argument("unknown planner '" + name + "'");
}

}  // namespace invd
