// The open-loop evaluator (METRICS.md "Open loop"): accumulates one planner's predictions against
// the ground truth, sample by sample, into L2 and collision rate at 1/2/3 s, map Chamfer AP,
// detection AP, minADE/minFDE/miss rate and smoothness.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "planner/dataset.h"
#include "planner/invdriver/eval/open_loop_geometry.h"
#include "planner/invdriver/eval/prediction.h"

namespace invd {

struct OpenLoopOptions {
  std::vector<double> map_thresholds = {0.5, 1.0, 1.5};       // m, Chamfer (MapTR)
  std::vector<double> det_thresholds = {0.5, 1.0, 2.0, 4.0};  // m, centre distance (nuScenes)
  int chamfer_points = 100;      // points per polyline resampled for the Chamfer distance
  double score_threshold = 0.5;  // predicted agents matched for motion, map for smoothness
  double match_distance = 2.0;   // m, GT agent <-> prediction centre distance for motion
  double miss_distance = 2.0;    // m, minFDE above this is a miss
  EgoGeometry ego;               // the ego box placed on plans (VAD's 4.084 x 1.85 m)
};

// A figure whose per-sample parts the evaluator keeps (OpenLoopEvaluator::samplesJson): over
// any set of samples it is Σnum / Σden of theirs (the square root of that where `root`: the RMS
// jerks), so that it can be resampled. Over all samples it is result()'s figure (to rounding),
// but for col_avg, which pools its steps (VAD's step weights) where result() averages the steps'
// rates, the steps' counts differing where the expert itself collides.
struct SampleFigure {
  const char* name;
  bool root;
};
const std::vector<SampleFigure>& sampleFigures();

class OpenLoopEvaluator {
 public:
  explicit OpenLoopEvaluator(const OpenLoopOptions& options = {});
  void add(const DatasetSample& gt, const OpenLoopPrediction& p);
  size_t samples() const { return samples_; }
  // Every figure by its METRICS.md name (null where it cannot be computed), plus "samples",
  // "plan_samples" (samples with a fully valid expert future), "smooth_map_gt",
  // "smooth_plan_gt". L2 in metres, collision rates as fractions, APs in [0, 1], smoothness in
  // radians per segment; roughness (trajectoryRoughness): "plan_jerk", "motion_jerk" (the most
  // probable mode of each confident agent, from its centre) as RMS m/s^3 and "plan_oscillation",
  // "motion_oscillation" as the share of heading-change pairs that flip sign, each with its
  // ground truth's "_gt"; "map_chamfer": the mean Chamfer distance (m) from each confident map
  // prediction to the nearest ground-truth element of its class.
  nlohmann::json result() const;
  // Per figure of sampleFigures(): {"root": bool, "num": [...], "den": [...]}, one entry a
  // sample in the order they were added (den 0 where the sample has nothing of the figure).
  nlohmann::json samplesJson() const;

 private:
  struct Det {
    double score;
    std::vector<uint8_t> tp;  // per threshold
  };
  void addPlan(const DatasetSample& gt, const OpenLoopPrediction& p);
  void addMap(const DatasetSample& gt, const OpenLoopPrediction& p);
  void addDetection(const DatasetSample& gt, const OpenLoopPrediction& p);
  void addMotion(const DatasetSample& gt, const OpenLoopPrediction& p);
  std::vector<double> totals() const;  // numerator, denominator per sampleFigures() entry

  OpenLoopOptions opt_;
  size_t samples_ = 0, plan_samples_ = 0, perception_samples_ = 0;
  std::vector<double> l2_sum_, l2_n_, col_hit_, col_n_;
  std::vector<std::vector<Det>> map_dets_, agent_dets_;  // per class
  std::vector<size_t> map_gts_, agent_gts_;
  double ade_sum_ = 0, fde_sum_ = 0;
  size_t motion_n_ = 0, misses_ = 0;
  double smooth_map_[2] = {0, 0}, smooth_map_gt_[2] = {0, 0};
  double smooth_plan_[2] = {0, 0}, smooth_plan_gt_[2] = {0, 0};
  Roughness rough_plan_, rough_plan_gt_, rough_motion_, rough_motion_gt_;
  double map_chamfer_[2] = {0, 0};
  std::vector<std::vector<double>> per_sample_;  // totals() added by each sample
};

}  // namespace invd
