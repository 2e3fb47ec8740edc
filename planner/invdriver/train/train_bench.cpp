#include "planner/invdriver/train/train_bench.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <tuple>

#include "planner/invdriver/bench.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/runtime.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/dataset_index.h"
#include "planner/invdriver/train/losses.h"

namespace invd {
namespace {

using Clock = std::chrono::steady_clock;

InvDriverModel seededModel(const InvDriverConfig& config) {
  torch::manual_seed(0);
  return InvDriverModel(config);
}

// Optimizer steps of a fresh model on the split's samples in turn, as train() takes them.
class TrainStepper {
 public:
  TrainStepper(const InvDriverConfig& config, const std::string& data_dir, bool cached_bev,
               int batch, int threads)
      : config_(config),
        data_(data_dir, /*preload=*/false),
        cached_bev_(cached_bev),
        batch_(batch),
        model_(seededModel(config)),
        params_(model_->parameters()),
        optimizer_(params_, torch::optim::AdamWOptions(1e-4).weight_decay(0.01)) {
    torch::set_num_threads(std::max(1, threads));
    retainFreedMemory();
    if (data_.size() == 0) throw std::runtime_error(data_dir + ": no samples under shards/");
    model_->train();
  }

  // parts (nullable) += the milliseconds of: the batch, forward, losses, backward, optimizer.
  void step(double* parts) {
    auto t = Clock::now();
    auto lap = [&](int part) {
      const auto now = Clock::now();
      if (parts) parts[part] += std::chrono::duration<double, std::milli>(now - t).count();
      t = now;
    };
    std::vector<SampleHandle> handles;
    std::vector<SampleRef> refs;
    for (int j = 0; j < batch_; ++j) {
      handles.push_back(data_.get(next_++ % data_.size()));
      refs.push_back(handles.back().ref());
    }
    Batch b = makeBatch(refs, config_, !cached_bev_);
    if (cached_bev_)
      b.input.bev =
          torch::randn({batch_, config_.embed_dim, config_.bev_size_y, config_.bev_size_x});
    lap(0);
    const ModelOutput out = model_->forward(b.input);
    lap(1);
    const LossTerms terms = computeLosses(out, b.targets, config_, true);
    lap(2);
    optimizer_.zero_grad();
    terms.at("total").backward();
    lap(3);
    torch::nn::utils::clip_grad_norm_(params_, 35.0);
    optimizer_.step();
    lap(4);
  }

 private:
  InvDriverConfig config_;
  ShardDataset data_;
  bool cached_bev_;
  int batch_;
  size_t next_ = 0;
  InvDriverModel model_;
  std::vector<torch::Tensor> params_;
  torch::optim::AdamW optimizer_;
};

}  // namespace

TrainBenchResult benchTrainingSteps(const InvDriverConfig& config, const std::string& data_dir,
                                    bool cached_bev, int batch, int threads, int iterations,
                                    int warmup) {
  TrainStepper stepper(config, data_dir, cached_bev, batch, threads);
  for (int i = 0; i < warmup; ++i) stepper.step(nullptr);
  std::vector<double> ms;
  double parts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < std::max(1, iterations); ++i) {
    const auto t0 = Clock::now();
    stepper.step(parts);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  TrainBenchResult r;
  r.batch = batch;
  r.threads = threads;
  r.iterations = int(ms.size());
  std::tie(r.step_ms_mean, r.step_ms_p95) = meanAndP95(ms);
  r.samples_per_s = 1000.0 * batch / std::max(r.step_ms_mean, 1e-9);
  const double n = double(ms.size());
  r.batch_ms = parts[0] / n;
  r.forward_ms = parts[1] / n;
  r.loss_ms = parts[2] / n;
  r.backward_ms = parts[3] / n;
  r.optimizer_ms = parts[4] / n;
  return r;
}

InferenceProfile profileTrainingSteps(const InvDriverConfig& config, const std::string& data_dir,
                                      bool cached_bev, int batch, int threads, int iterations,
                                      int warmup) {
  TrainStepper stepper(config, data_dir, cached_bev, batch, threads);
  return profileCalls([&] { stepper.step(nullptr); }, threads, iterations, warmup);
}

}  // namespace invd
