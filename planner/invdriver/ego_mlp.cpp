#include "planner/invdriver/ego_mlp.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace invd {
namespace {
constexpr const char* kConfigKey = "ego_mlp_config";
constexpr int64_t kInputs = 6;  // speed, accel, yaw rate, command one-hot (3)
}  // namespace

nlohmann::json toJson(const EgoMlpConfig& c) {
  return {{"hidden", c.hidden},
          {"layers", c.layers},
          {"future_steps", c.future_steps},
          {"speed_scale", c.speed_scale},
          {"accel_scale", c.accel_scale},
          {"yaw_rate_scale", c.yaw_rate_scale},
          {"output_scale", c.output_scale},
          {"ego_status", c.ego_status},
          {"target", c.target},
          {"target_scale", c.target_scale}};
}

EgoMlpConfig egoMlpConfigFromJson(const nlohmann::json& j) {
  EgoMlpConfig c;
  for (const auto& [k, v] : j.items()) {
    if (k == "hidden")
      c.hidden = v;
    else if (k == "layers")
      c.layers = v;
    else if (k == "future_steps")
      c.future_steps = v;
    else if (k == "speed_scale")
      c.speed_scale = v;
    else if (k == "accel_scale")
      c.accel_scale = v;
    else if (k == "yaw_rate_scale")
      c.yaw_rate_scale = v;
    else if (k == "output_scale")
      c.output_scale = v;
    else if (k == "ego_status")
      c.ego_status = v;
    else if (k == "target")
      c.target = v;
    else if (k == "target_scale")
      c.target_scale = v;
    else
      throw std::invalid_argument("EgoMlpConfig: unknown key '" + k + "'");
  }
  if (c.hidden <= 0 || c.layers <= 0 || c.future_steps <= 0)
    throw std::invalid_argument("EgoMlpConfig: hidden, layers and future_steps must be positive");
  return c;
}

EgoMlpImpl::EgoMlpImpl(const EgoMlpConfig& config) : config_(config) {
  torch::nn::Sequential seq;
  int64_t in = kInputs + (config.target ? 2 : 0);
  for (int i = 0; i < config.layers; ++i) {
    seq->push_back(torch::nn::Linear(in, config.hidden));
    seq->push_back(torch::nn::Functional(torch::relu));
    in = config.hidden;
  }
  seq->push_back(torch::nn::Linear(in, int64_t(config.future_steps) * 2));
  net = register_module("net", seq);
}

torch::Tensor EgoMlpImpl::forward(const torch::Tensor& ego_status, const torch::Tensor& command,
                                  const torch::Tensor& target) {
  const auto& c = config_;
  auto scale = torch::tensor({1.0 / c.speed_scale, 1.0 / c.accel_scale, 1.0 / c.yaw_rate_scale},
                             ego_status.options());
  auto status = c.ego_status ? ego_status * scale : torch::zeros_like(ego_status);
  std::vector<torch::Tensor> in = {
      status, torch::one_hot(command.to(torch::kLong), 3).to(ego_status.scalar_type())};
  if (c.target) {
    TORCH_CHECK(target.defined() && target.sizes() == torch::IntArrayRef({ego_status.size(0), 2}),
                "EgoMlp: this model reads the target point, (B, 2)");
    in.push_back(target.to(ego_status.options()) / c.target_scale);
  }
  auto x = torch::cat(in, 1);
  return (net->forward(x) * c.output_scale).view({ego_status.size(0), c.future_steps, 2});
}

void saveEgoMlp(const std::string& path, EgoMlp& model) {
  torch::serialize::OutputArchive archive;
  model->save(archive);
  archive.write(kConfigKey, c10::IValue(toJson(model->config()).dump()));
  archive.save_to(path);
}

EgoMlpConfig readEgoMlpConfig(const std::string& path) {
  torch::serialize::InputArchive archive;
  archive.load_from(path);
  c10::IValue v;
  if (!archive.try_read(kConfigKey, v) || !v.isString())
    throw std::runtime_error(path + " is not an ego-MLP checkpoint (no " + kConfigKey + ")");
  return egoMlpConfigFromJson(nlohmann::json::parse(v.toStringRef()));
}

EgoMlp loadEgoMlp(const std::string& path) {
  EgoMlp model(readEgoMlpConfig(path));
  torch::serialize::InputArchive archive;
  archive.load_from(path);
  model->load(archive);
  return model;
}

}  // namespace invd
