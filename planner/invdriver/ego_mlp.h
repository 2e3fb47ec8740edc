// The ego-status-only baseline: an MLP from (speed, acceleration, yaw rate, command one-hot) to
// the 6 future ego positions (0.5 s apart, ego frame), its L1 loss and its checkpoint format.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "planner/invdriver/losses.h"

namespace invd {

struct EgoMlpConfig {
  int hidden = 128;
  int layers = 2;        // hidden layers
  int future_steps = 6;  // 0.5 s apart
  // Fixed input scales (speed m/s, acceleration m/s^2, yaw rate rad/s) and output scale (m).
  double speed_scale = 10.0, accel_scale = 3.0, yaw_rate_scale = 0.5, output_scale = 10.0;
};

nlohmann::json toJson(const EgoMlpConfig& c);
// Missing keys keep their defaults; unknown keys throw std::invalid_argument.
EgoMlpConfig egoMlpConfigFromJson(const nlohmann::json& j);

class EgoMlpImpl : public torch::nn::Module {
 public:
  explicit EgoMlpImpl(const EgoMlpConfig& config = {});
  // ego_status (B, 3), command (B) int64 -> (B, future_steps, 2) positions in metres.
  torch::Tensor forward(const torch::Tensor& ego_status, const torch::Tensor& command);
  const EgoMlpConfig& config() const { return config_; }
  torch::nn::Sequential net{nullptr};

 private:
  EgoMlpConfig config_;
};
TORCH_MODULE(EgoMlp);

// {"plan_l1": mean |error| over valid future coordinates, "total": the same}.
LossTerms egoMlpLoss(const torch::Tensor& plan, const std::vector<SampleTargets>& targets);

// A torch archive of the parameters plus "ego_mlp_config" (JSON).
void saveEgoMlp(const std::string& path, EgoMlp& model);
EgoMlpConfig readEgoMlpConfig(const std::string& path);
// Builds the model from the checkpoint's config and loads it. Throws std::runtime_error for a
// file that is not an ego-MLP checkpoint.
EgoMlp loadEgoMlp(const std::string& path);

}  // namespace invd
