#include "planner/invdriver/inference.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "planner/invdriver/eval/decode.h"
#include "planner/invdriver/model/ego_motion.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/profiled_stage.h"
#include "planner/invdriver/runtime.h"
#include "planner/invdriver/train/batch.h"

namespace invd {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

struct InvDriverPlanner::Impl {
  InvDriverConfig config;
  InvDriverPlannerOptions options;
  CameraRig rig;
  InvDriverModel model{nullptr};
  Timing timing;
  // temporal_bev: the last planning call's trunk BEV features and odometry.
  torch::Tensor last_bev;
  OdometryReading last_odometry;

  Impl(const InvDriverConfig& c, const CameraRig& r, const InvDriverPlannerOptions& o)
      : config(c), options(o), rig(r) {
    validate(config);
    if (int(rig.cameras.size()) != config.num_cameras)
      throw std::invalid_argument("InvDriverPlanner: the rig has " +
                                  std::to_string(rig.cameras.size()) + " cameras, the model " +
                                  std::to_string(config.num_cameras));
    if (options.retain_freed_memory) retainFreedMemory();
    torch::set_num_threads(std::max(1, options.threads));
    torch::manual_seed(options.seed);
    model = InvDriverModel(config);
    if (!options.checkpoint.empty()) loadCheckpoint(options.checkpoint, model);
    model->eval();
    model->setReferenceKernels(options.reference_kernels);
  }

  // One planning call, each stage timed: the model input, the model, the decoding. `odometry`
  // is the observation's (temporal_bev: the last call's features are fused when it was the
  // previous tick, temporalPredecessor).
  template <typename MakeInput>
  Plan timedPlan(MakeInput&& make_input, const OdometryReading& odometry = {}) {
    torch::InferenceMode guard;
    auto t0 = Clock::now();
    ModelInput in = profiledStage("invd::preprocess", make_input);
    if (config.temporal_bev && last_bev.defined() && temporalPredecessor(last_odometry, odometry)) {
      const EgoMotion m = deadReckoning(last_odometry, odometry);
      in.bev_prev = last_bev;
      in.prev_motion = torch::tensor({m.dx, m.dy, m.dyaw}, torch::kFloat).view({1, 3});
      in.prev_valid = torch::ones({1});
    }
    timing.preprocess_ms = msSince(t0);
    auto t1 = Clock::now();
    ModelOutput out = model(in);
    if (config.temporal_bev) {
      last_bev = out.bev;
      last_odometry = odometry;
    }
    timing.model_ms = msSince(t1);
    auto t2 = Clock::now();
    Plan plan = profiledStage("invd::postprocess", [&] { return postprocess(out, in.command); });
    timing.postprocess_ms = msSince(t2);
    return plan;
  }

  // The one decoding of evaluation and inference (decode.h); command (1) int64.
  Plan postprocess(const ModelOutput& out, const torch::Tensor& command) const {
    return planFromPrediction(decodePredictions(out, command, config).at(0), config.plan_dt,
                              options.map_score_threshold, options.agent_score_threshold,
                              config.plan_stop_speed);
  }
};

InvDriverPlanner::InvDriverPlanner(const InvDriverConfig& config, const CameraRig& rig,
                                   const InvDriverPlannerOptions& options)
    : impl_(std::make_unique<Impl>(config, rig, options)) {}

InvDriverPlanner::~InvDriverPlanner() = default;

std::unique_ptr<InvDriverPlanner> InvDriverPlanner::fromCheckpoint(
    const std::string& checkpoint, const CameraRig& rig, InvDriverPlannerOptions options) {
  options.checkpoint = checkpoint;
  return std::make_unique<InvDriverPlanner>(readCheckpointConfig(checkpoint), rig, options);
}

bool InvDriverPlanner::needsImages() const { return !groundTruthPerception(impl_->config); }

Plan InvDriverPlanner::planScene(const DatasetSample& scene, uint64_t noise_key) {
  if (!groundTruthPerception(impl_->config))
    throw std::logic_error("InvDriverPlanner: planScene needs perception ground_truth");
  return impl_->timedPlan([&] { return groundTruthInput(scene, impl_->config, noise_key); });
}

Plan InvDriverPlanner::plan(const Observation& obs) {
  Impl& m = *impl_;
  if (groundTruthPerception(m.config))
    throw std::logic_error(
        "InvDriverPlanner: perception ground_truth is privileged: it plans "
        "from the scene (InvDriverGtPlanner)");
  return m.timedPlan(
      [&] {
        return observationInput(obs, m.rig, m.config);  // the training preprocessing
      },
      {obs.time, obs.speed, obs.yaw_rate});
}

const InvDriverConfig& InvDriverPlanner::config() const { return impl_->config; }
int64_t InvDriverPlanner::parameterCount() const { return invd::parameterCount(*impl_->model); }
InvDriverPlanner::Timing InvDriverPlanner::lastTiming() const { return impl_->timing; }

}  // namespace invd
