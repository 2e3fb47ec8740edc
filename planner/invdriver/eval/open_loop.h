// Open-loop evaluation on a dataset split (METRICS.md "Open loop"): InVDriver, constant velocity
// and the ego MLP on the same samples, written as open_loop.json, open_loop.md and BEV drawings.
// Includes the pieces (evaluator, geometry, AP, decoding, drawing, report) for its callers.
#pragma once

#include <string>

#include "planner/invdriver/eval/decode.h"
#include "planner/invdriver/eval/open_loop_ap.h"
#include "planner/invdriver/eval/open_loop_draw.h"
#include "planner/invdriver/eval/open_loop_eval.h"
#include "planner/invdriver/eval/open_loop_geometry.h"
#include "planner/invdriver/eval/open_loop_report.h"

namespace invd {

struct EvalOptions {
  std::string weights;          // InVDriver checkpoint; empty: skipped
  std::string ego_mlp_weights;  // ego-MLP checkpoint; empty: skipped
  std::string data_dir;         // split, DIR/shards/*.shard
  std::string out_dir;          // open_loop.json, open_loop.md, bev_*.png
  int threads = 2;
  int max_samples = -1;  // > 0: that many samples spread evenly over the split
  int batch_size = 4;
  int bev_images = 4;  // BEV drawings of predictions against the ground truth
  OpenLoopOptions metrics;
};

// Runs InVDriver, constant-velocity and the ego MLP on the same samples. Returns 0, or 1 on
// bad inputs (message on stderr).
int evaluate(const EvalOptions& options);

}  // namespace invd
