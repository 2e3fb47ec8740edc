// Training throughput for `invdrive bench train`: optimizer steps of a config on samples of a
// real split, batches made as train() makes them. Torch-free header.
#pragma once

#include <string>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/profile.h"

namespace invd {

struct TrainBenchResult {
  int batch = 0, threads = 0, iterations = 0;
  double step_ms_mean = 0, step_ms_p95 = 0;
  double samples_per_s = 0;  // batch / mean step time
  // Where a step's time goes (means): making the batch, the model's forward, the losses
  // (matching included), backward, and gradient clipping with the optimizer step.
  double batch_ms = 0, forward_ms = 0, loss_ms = 0, backward_ms = 0, optimizer_ms = 0;
};

// `iterations` timed steps (after `warmup` untimed ones) of the config's model from random
// weights: the batch made from the split's samples in turn (JPEG decoding and targets
// included), forward, losses, backward, gradient clipping and AdamW. cached_bev: the batch
// carries random BEV features of the cache's shape instead of images, as training on a
// BevCache does. The model and losses are train()'s (the trainee's second stage). Throws
// std::runtime_error naming data_dir if it has no samples.
TrainBenchResult benchTrainingSteps(const InvDriverConfig& config, const std::string& data_dir,
                                    bool cached_bev, int batch = 4, int threads = 2,
                                    int iterations = 10, int warmup = 2);

// The same steps under LibTorch's profiler (profile.h): forward and backward operators, and the
// model's stages (forward only).
InferenceProfile profileTrainingSteps(const InvDriverConfig& config, const std::string& data_dir,
                                      bool cached_bev, int batch = 4, int threads = 2,
                                      int iterations = 5, int warmup = 2);

}  // namespace invd
