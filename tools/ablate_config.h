// The ablation file of `invdrive ablate` (planner/configs/table2/table2.yaml): the rows (model
// configs), training seeds, one training recipe for all rows, and the open- and closed-loop
// evaluations. Paths are relative to the file; loadAblation resolves and checks them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/world/camera_rig.h"

namespace invd {

struct AblationRow {
  std::string name;    // folder name under DIR/rows/ ([A-Za-z0-9._-]+)
  std::string label;   // shown in the table (default: name)
  std::string config;  // InVDriver config YAML
};

// As `invdrive train` takes them (tools/commands.h TrainArgs); `overrides` are InvDriverConfig
// keys applied on top of every row's config (e.g. a smaller profile in a test).
struct AblationRecipe {
  std::string data, validation;  // training and validation split folders (validation optional)
  std::string init, prior_from;  // optional checkpoints (fine-tuning, an ego-MLP plan prior)
  // Optional: every row starts from the fitting tensors of these checkpoints (train
  // --init-parts; the shared camera trunk) and trains on a BEV cache of `data` (--bev-cache).
  // A missing cache is written once, before any row trains, from cache_weights (default: the
  // first of init_parts) with `invdrive cache-features`.
  std::vector<std::string> init_parts;
  std::string bev_cache, cache_weights;
  int steps = 3000, batch = 2, warmup = 100, stage1_steps = 600, eval_every = 500, threads = 2;
  // Passed to train when not 1.
  int oversample_turns = 1, oversample_braking = 1, oversample_stopping = 1;
  double lr = 4e-4, checkpoint_minutes = 5;
  nlohmann::json overrides = nlohmann::json::object();
};

struct AblationOpenLoop {
  std::string data;  // split folder
  int max_samples = 120, threads = 2;
};

struct AblationClosedLoop {
  std::string suite, loop_config;
  int workers = 2, threads = 1;
  int width = CameraRig::kDefaultWidth, height = CameraRig::kDefaultHeight;  // camera images
  int min_seeds = 3;  // every scenario of the suite must have at least this many seeds
};

struct AblationBootstrap {
  int resamples = 2000;
  long long seed = 20240601;
  double confidence = 0.95;
};

struct AblationConfig {
  std::string file, name = "table2";
  std::vector<AblationRow> rows;
  std::string full;  // the row every other row is compared to (default: the last)
  std::vector<int> seeds = {0, 1};
  AblationRecipe recipe;
  AblationOpenLoop open_loop;
  AblationClosedLoop closed_loop;
  AblationBootstrap bootstrap;
};

// Throws ConfigError "FILE:LINE:COL: key: what" on malformed YAML, unknown or missing keys,
// out-of-range values, missing files or folders and duplicate row names.
AblationConfig loadAblation(const std::string& path);

// The resolved config as JSON (table2.json records it).
nlohmann::json toJson(const AblationConfig& c);

}  // namespace invd
