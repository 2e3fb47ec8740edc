// Training for InVDriver and the ego-MLP baseline: AdamW, linear warm-up + cosine schedule,
// gradient clipping, VAD's two stages, validation, resumable checkpoints, a loss log and its plot.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/model/config.h"
#include "planner/invdriver/train/loss_log.h"  // plotLossCsv: the plot of the loss log
#include "planner/invdriver/train/oversampling.h"

namespace invd {

class TrainingGroup;  // distributed.h

struct TrainOptions {
  std::string config_path;  // informational (recorded in the sidecar); the caller loads `model`
  InvDriverConfig model;
  bool ego_mlp = false;  // train the ego-status-only MLP instead (L1 on the valid future steps)
  EgoMlpConfig ego_mlp_config;

  std::string data_dir;  // DIR/shards/*.shard
  std::string eval_dir;  // validation split; empty: no validation
  std::string out;       // checkpoint, e.g. planner/weights/invdriver-masked.pt
  bool preload = true;   // keep the training shards in memory

  int threads = 2;
  uint64_t seed = 0;
  bool resume = false;  // continue from <out>.train.pt if it exists (else start afresh)
  // A fresh run starts from this checkpoint's weights (same architecture), not from the seed's
  // initialisation: DAgger's fine-tuning. The optimizer and schedule start afresh.
  std::string init_from;
  // Or it starts from the tensors of these checkpoints that fit the model by name and shape,
  // whatever their configs (initFromParts in trainee.h), later ones over earlier ones.
  std::vector<std::string> init_parts;
  // A fresh run of a plan_prior model loads this ego-MLP checkpoint into the prior (after
  // init_from) and zeroes the decoder head's output layer (initPlanPrior).
  std::string prior_from;

  // A BevCache of data_dir (bev_cache.h): training batches read the trunk's BEV features from
  // it instead of the images, so backbone, depth head, BEV encoder and dense heads keep the
  // weights they start with; validation still runs the whole model on the images. Empty: none.
  std::string bev_cache;
  Oversampling oversampling;  // rare cases repeated per epoch (needs preload)

  int batch_size = 2;
  int steps = 20000;
  double lr = 2e-4;
  double weight_decay = 0.01;
  int warmup_steps = 500;
  double warmup_ratio = 1.0 / 3;  // first warm-up lr / lr (mmcv's linear warm-up)
  double min_lr_ratio = 1e-3;     // cosine floor / lr (VAD)
  double grad_clip = 35;          // max L2 norm of all gradients (VAD); <= 0: off
  int stage1_steps = 0;  // steps with planning losses off (VAD's perception/prediction stage)

  double checkpoint_minutes = 5;
  int eval_every = 500;            // validation every N steps and at the end; <= 0: only at the end
  int eval_samples = 64;           // fixed subset of the validation split
  int log_every = 10;              // progress line every N steps
  double time_budget_minutes = 0;  // > 0: stop cleanly (checkpoint) once reached
  int stop_after_steps = -1;       // >= 0: stop cleanly after this global step (a cut-off run)
  bool quiet = false;              // no progress lines
  // Polled before every step: a nonzero value (a signal number) stops the run cleanly, with a
  // checkpoint, and TrainSummary::signal holds it. Unset: never.
  std::function<int()> stop_signal;
  // Data-parallel: this process is one rank of the group (distributed.h); every rank runs train()
  // with the same options. batch_size is per rank; rank 0 alone writes the checkpoint, its resume
  // state, the loss log and the progress lines. Null: one process.
  TrainingGroup* group = nullptr;
};

struct TrainSummary {
  int start_step = 0;                  // where this invocation began (> 0 when resumed)
  int step = 0;                        // optimizer steps done in total
  bool finished = false;               // reached opts.steps
  std::map<std::string, double> last;  // loss terms of the last step ("total" included)
  double val_total = -1;               // last validation loss (-1: none)
  double samples_per_s = 0;            // training throughput of this invocation
  double seconds = 0;
  int signal = 0;  // the stop signal that ended it (TrainOptions::stop_signal)
};

// Returns 0 when the run finished or stopped cleanly (budget, stop_after_steps), 1 on bad
// options or data, 2 when a loss or gradient became NaN/inf (nothing is saved: the last
// checkpoint stays). Writes <out>, <out>.train.pt (resume state: model, optimizer, step, torch
// RNG), and the loss log and curve lossLogPath(<out>, "csv" / "png").
int train(const TrainOptions& opts, TrainSummary* summary = nullptr);

// The learning rate before optimizer step `step` (0-based).
double learningRate(const TrainOptions& opts, int step);

// Sidecar path of a checkpoint.
std::string trainStatePath(const std::string& out);
// The loss log ("csv") or its plot ("png") of a checkpoint: DIR/STEM.loss.EXT beside it, so
// that several runs can share a folder.
std::string lossLogPath(const std::string& out, const std::string& ext);

}  // namespace invd
