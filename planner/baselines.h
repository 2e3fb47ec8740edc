// Rule-based planners: sumo-expert (SUMO drives), idm (privileged lane following with IDM,
// signals and pedestrians; PDM-Closed-like) and constant-velocity (naive). The factory
// (planner/planner_factory.h) builds them by name.
#pragma once

#include "planner/planner.h"

namespace invd {

struct IdmConfig {
  double max_accel = 1.5;          // m/s^2
  double comfort_decel = 2.5;      // m/s^2
  double time_headway = 1.2;       // s
  double min_gap = 3.0;            // m, bumper to bumper
  double max_lateral_accel = 2.0;  // m/s^2, curve speed limit
  double horizon = 3.0;            // s
  double dt = 0.5;                 // s between plan points
};

class SumoExpertPlanner : public PrivilegedPlanner {
 public:
  std::string name() const override { return "sumo-expert"; }
  bool sumoDrivesEgo() const override { return true; }

 protected:
  Plan planWithScene(const Observation&, const Scene&) override { return {}; }
};

class ConstantVelocityPlanner : public Planner {
 public:
  std::string name() const override { return "constant-velocity"; }
  Plan plan(const Observation& obs) override;
};

class IdmPlanner : public PrivilegedPlanner {
 public:
  explicit IdmPlanner(const IdmConfig& config = {}) : config_(config) {}
  std::string name() const override { return "idm"; }

 protected:
  Plan planWithScene(const Observation& obs, const Scene& scene) override;

 private:
  IdmConfig config_;
};

}  // namespace invd
