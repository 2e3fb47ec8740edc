// InVDriver on ground-truth perception as the privileged planner it is: the loop hands it the
// Scene, which it turns into the labels a dataset sample holds (labelScene) and plans from.
// Torch-free header.
#pragma once

#include <memory>
#include <string>

#include "planner/invdriver/inference.h"
#include "planner/planner.h"

namespace invd {

class InvDriverGtPlanner : public PrivilegedPlanner {
 public:
  // `planner` must be built from a config with perception ground_truth (std::invalid_argument
  // otherwise).
  explicit InvDriverGtPlanner(std::unique_ptr<InvDriverPlanner> planner);
  std::string name() const override { return "invdriver"; }
  bool needsSceneMap() const override { return true; }
  InvDriverPlanner& model() { return *planner_; }

 protected:
  Plan planWithScene(const Observation& obs, const Scene& scene) override;

 private:
  std::unique_ptr<InvDriverPlanner> planner_;
};

}  // namespace invd
