#include "planner/invdriver/ego_mlp_planner.h"

#include "planner/invdriver/ego_mlp.h"

namespace invd {

struct EgoMlpPlanner::Impl {
  EgoMlp model{nullptr};
};

EgoMlpPlanner::EgoMlpPlanner(const std::string& checkpoint) : impl_(new Impl) {
  impl_->model = loadEgoMlp(checkpoint);
  impl_->model->eval();
}

EgoMlpPlanner::~EgoMlpPlanner() = default;

Plan EgoMlpPlanner::plan(const Observation& obs) {
  torch::NoGradGuard no_grad;
  const auto status =
      torch::tensor({obs.speed, obs.accel, obs.yaw_rate}, torch::kFloat).view({1, 3});
  const auto command = torch::tensor({int64_t(obs.command)}, torch::kLong);
  const auto target =
      torch::tensor({float(obs.target.x()), float(obs.target.y())}, torch::kFloat).view({1, 2});
  const auto points =
      impl_->model->forward(status, command, target).to(torch::kDouble).contiguous();
  const auto a = points.accessor<double, 3>();
  Trajectory t;
  for (int64_t k = 0; k < a.size(1); ++k) t.points.emplace_back(a[0][k][0], a[0][k][1]);
  t.score = 1;
  Plan p;
  p.modes.push_back(t);
  return p;
}

}  // namespace invd
