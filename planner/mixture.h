// DAgger's mixture policy for on-policy data: every planning call the teacher (a privileged
// planner) plans from the current state, and its plan labels that state; the plan executed is
// the teacher's with probability beta, else the learner's. Optionally the executed plan is
// perturbed now and then (ChauffeurNet), so the data hold recoveries that the teacher labels.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <random>

#include "planner/labelled_planner.h"

namespace invd {

struct MixtureOptions {
  double beta = 0.5;  // probability that the teacher's plan is executed at a planning call
  uint64_t seed = 0;
  // Per planning call, the probability that a perturbation starts (when none is running).
  double perturb_probability = 0;
  double perturb_lateral = 2.0;    // m: the offset is drawn from [-this, this]
  double perturb_heading = 0.349;  // rad (20 deg): the heading error likewise
  double perturb_duration = 1.5;   // s the perturbed plans are executed
  double perturb_recovery = 3.0;   // s after one ends before another may start
};

// Privileged, since the teacher is; the learner is handed the Scene only if it is privileged.
class MixturePlanner : public LabelledPlanner {
 public:
  MixturePlanner(std::unique_ptr<Planner> learner, std::unique_ptr<Planner> teacher,
                 const MixtureOptions& options);
  std::string name() const override;
  bool needsImages() const override { return learner_->needsImages(); }
  bool needsSceneMap() const override {
    return learner_->needsSceneMap() || teacher_->needsSceneMap();
  }

  int calls() const { return calls_; }
  int teacherCalls() const { return teacher_calls_; }
  int perturbedCalls() const { return perturbed_calls_; }

 protected:
  Plan planWithScene(const Observation& obs, const Scene& scene) override;

 private:
  double uniform();  // [0, 1), the same on every platform
  Plan perturb(const Plan& plan, double elapsed) const;

  std::unique_ptr<Planner> learner_;
  std::unique_ptr<PrivilegedPlanner> teacher_;
  MixtureOptions options_;
  std::mt19937_64 rng_;
  int calls_ = 0, teacher_calls_ = 0, perturbed_calls_ = 0;
  double perturb_start_ = -1, perturb_lateral_ = 0, perturb_heading_ = 0;
  double perturb_end_ = -1e9;
};

// Shifts a plan's points sideways by lateral * (k / n) and turns them by heading about the
// ego origin: the executed plan of a perturbation.
Plan offsetPlan(const Plan& plan, double lateral, double heading);

}  // namespace invd
