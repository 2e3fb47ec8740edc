// The ego-status MLP baseline as a closed-loop planner: it sees only speed, acceleration, yaw
// rate and the command (no cameras, no scene), the AD-MLP shortcut driven for real.
#pragma once

#include <memory>
#include <string>

#include "planner/planner.h"

namespace invd {

class EgoMlpPlanner : public Planner {
 public:
  // Throws std::runtime_error for a file that is not an ego-MLP checkpoint.
  explicit EgoMlpPlanner(const std::string& checkpoint);
  ~EgoMlpPlanner() override;
  std::string name() const override { return "ego-mlp"; }
  Plan plan(const Observation& obs) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace invd
