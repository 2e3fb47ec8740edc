#include "planner/mixture.h"

#include <cmath>
#include <stdexcept>

namespace invd {

MixturePlanner::MixturePlanner(std::unique_ptr<Planner> learner, std::unique_ptr<Planner> teacher,
                               const MixtureOptions& options)
    : learner_(std::move(learner)),
      options_(options),
      rng_(options.seed * 0x9E3779B97F4A7C15ull + 1) {
  if (!learner_ || !teacher) throw std::invalid_argument("mixture: learner and teacher needed");
  if (!teacher->privileged() || teacher->sumoDrivesEgo())
    throw std::invalid_argument("mixture: the teacher '" + teacher->name() +
                                "' must be a privileged planner that plans (e.g. idm)");
  teacher_.reset(static_cast<PrivilegedPlanner*>(teacher.release()));
  if (!(options_.beta >= 0 && options_.beta <= 1))
    throw std::invalid_argument("mixture: beta must lie in [0, 1]");
}

std::string MixturePlanner::name() const {
  return "mixture(" + learner_->name() + ", " + teacher_->name() + ")";
}

double MixturePlanner::uniform() { return double(rng_() >> 11) * 0x1.0p-53; }

Plan offsetPlan(const Plan& plan, double lateral, double heading) {
  Plan out = plan;
  const double c = std::cos(heading), s = std::sin(heading);
  for (Trajectory& t : out.modes) {
    const double n = double(t.points.size());
    for (size_t k = 0; k < t.points.size(); ++k) {
      const Vec2 p = t.points[k];
      t.points[k] = Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y() + lateral * (k + 1) / n);
    }
  }
  return out;
}

Plan MixturePlanner::perturb(const Plan& plan, double elapsed) const {
  // Full strength at the start, fading out over the second half of the perturbation.
  const double fade = std::clamp(2.0 * (1.0 - elapsed / options_.perturb_duration), 0.0, 1.0);
  return offsetPlan(plan, fade * perturb_lateral_, fade * perturb_heading_);
}

Plan MixturePlanner::planWithScene(const Observation& obs, const Scene& scene) {
  ++calls_;
  const Plan teacher = teacher_->plan(obs, scene);
  // Draw in a fixed order every call so that beta does not change the perturbation schedule.
  const bool teacher_drives = uniform() < options_.beta;
  const double start_draw = uniform(), lateral = uniform(), heading = uniform();
  if (perturb_start_ >= 0 && obs.time - perturb_start_ >= options_.perturb_duration - 1e-9) {
    perturb_start_ = -1;
    perturb_end_ = obs.time;
  }
  const bool recovered = obs.time - perturb_end_ >= options_.perturb_recovery - 1e-9;
  if (perturb_start_ < 0 && recovered && start_draw < options_.perturb_probability) {
    perturb_start_ = obs.time;
    perturb_lateral_ = (2 * lateral - 1) * options_.perturb_lateral;
    perturb_heading_ = (2 * heading - 1) * options_.perturb_heading;
  }
  const bool perturbed = perturb_start_ >= 0;
  Plan executed = teacher_drives ? teacher : planFrom(*learner_, obs, scene);
  if (perturbed) executed = perturb(executed, obs.time - perturb_start_);
  teacher_calls_ += teacher_drives;
  perturbed_calls_ += perturbed;
  if (on_plan) on_plan({obs, scene, teacher, teacher_drives, perturbed});
  return executed;
}

}  // namespace invd
