// The resume state of a training run, the sidecar <out>.train.pt (trainStatePath): the model's
// and optimizer's state, torch's CPU RNG and a JSON record of the step and the run it belongs to.
#pragma once

#include <torch/torch.h>

#include <cstddef>
#include <string>

namespace invd {

class Trainee;
struct TrainOptions;

// What a sidecar records about its run; only the same run (kind, architecture, seed, batch size,
// training set) may resume it.
struct TrainRun {
  const TrainOptions& opts;
  Trainee& trainee;
  size_t train_samples;
  size_t epoch_size;  // draws per epoch (> train_samples when oversampling)
};

// Writes the sidecar atomically: `run` at optimizer step `step` after `train_seconds` of training
// in all (every invocation of the run).
void saveTrainState(const std::string& path, const TrainRun& run,
                    const torch::optim::Optimizer& optimizer, int step, double train_seconds);

// Restores the module, `optimizer` and the RNG from a sidecar of the same run and sets *step and
// *train_seconds. Returns why not when the sidecar belongs to another run (nothing is restored);
// throws when it cannot be read. Warns on stderr when only the step count differs.
std::string resumeTrainState(const std::string& path, const TrainRun& run,
                             torch::optim::Optimizer& optimizer, int* step, double* train_seconds);

}  // namespace invd
