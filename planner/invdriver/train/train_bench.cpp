#include "planner/invdriver/train/train_bench.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "planner/invdriver/runtime.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/dataset_index.h"
#include "planner/invdriver/train/trainee.h"

namespace invd {

TrainBenchResult benchTrainingSteps(const InvDriverConfig& config, const std::string& data_dir,
                                    bool cached_bev, int batch, int threads, int iterations,
                                    int warmup) {
  torch::set_num_threads(std::max(1, threads));
  retainFreedMemory();
  const ShardDataset data(data_dir, /*preload=*/false);
  if (data.size() == 0) throw std::runtime_error(data_dir + ": no samples under shards/");
  torch::manual_seed(0);
  auto trainee = makeInvDriverTrainee(config);
  auto params = trainee->module().parameters();
  torch::optim::AdamW optimizer(params, torch::optim::AdamWOptions(1e-4).weight_decay(0.01));
  trainee->module().train();
  std::vector<double> ms;
  size_t next = 0;
  for (int it = 0; it < warmup + iterations; ++it) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<SampleHandle> handles;
    std::vector<SampleRef> refs;
    for (int j = 0; j < batch; ++j) {
      handles.push_back(data.get(next++ % data.size()));
      refs.push_back(handles.back().ref());
    }
    Batch b = makeBatch(refs, config, !cached_bev);
    if (cached_bev)
      b.input.bev = torch::randn({batch, config.embed_dim, config.bev_size_y, config.bev_size_x});
    const LossTerms terms = trainee->losses(b, true);
    optimizer.zero_grad();
    terms.at("total").backward();
    torch::nn::utils::clip_grad_norm_(params, 35.0);
    optimizer.step();
    const double dt =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (it >= warmup) ms.push_back(dt);
  }
  TrainBenchResult r;
  r.batch = batch;
  r.threads = threads;
  r.iterations = iterations;
  for (double v : ms) r.step_ms_mean += v / double(ms.size());
  std::sort(ms.begin(), ms.end());
  r.step_ms_p95 = ms[std::min(ms.size() - 1, size_t(0.95 * double(ms.size())))];
  r.samples_per_s = 1000.0 * batch / std::max(r.step_ms_mean, 1e-9);
  return r;
}

}  // namespace invd
