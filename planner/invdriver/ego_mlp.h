// The ego-status-only baseline: an MLP from (speed, acceleration, yaw rate, command one-hot and,
// optionally, the navigation target point) to the 6 future ego positions (0.5 s apart, ego
// frame) and its checkpoint format (its L1 loss: egoMlpLoss in losses.h).
#pragma once

#include <torch/torch.h>

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace invd {

struct EgoMlpConfig {
  int hidden = 128;
  int layers = 2;        // hidden layers
  int future_steps = 6;  // 0.5 s apart
  // Fixed input scales (speed m/s, acceleration m/s^2, yaw rate rad/s) and output scale (m).
  double speed_scale = 10.0, accel_scale = 3.0, yaw_rate_scale = 0.5, output_scale = 10.0;
  bool ego_status = true;      // false: speed, acceleration and yaw rate are read as zeros
  bool target = false;         // also reads the route point 30 m ahead (ego frame)
  double target_scale = 30.0;  // m
};

nlohmann::json toJson(const EgoMlpConfig& c);
// Missing keys keep their defaults; unknown keys throw std::invalid_argument.
EgoMlpConfig egoMlpConfigFromJson(const nlohmann::json& j);

class EgoMlpImpl : public torch::nn::Module {
 public:
  explicit EgoMlpImpl(const EgoMlpConfig& config = {});
  // ego_status (B, 3), command (B) int64, target (B, 2) metres (read only when config().target)
  // -> (B, future_steps, 2) positions in metres.
  torch::Tensor forward(const torch::Tensor& ego_status, const torch::Tensor& command,
                        const torch::Tensor& target = {});
  const EgoMlpConfig& config() const { return config_; }
  torch::nn::Sequential net{nullptr};

 private:
  EgoMlpConfig config_;
};
TORCH_MODULE(EgoMlp);

// A torch archive of the parameters plus "ego_mlp_config" (JSON).
void saveEgoMlp(const std::string& path, EgoMlp& model);
EgoMlpConfig readEgoMlpConfig(const std::string& path);
// Builds the model from the checkpoint's config and loads it. Throws std::runtime_error for a
// file that is not an ego-MLP checkpoint.
EgoMlp loadEgoMlp(const std::string& path);

}  // namespace invd
