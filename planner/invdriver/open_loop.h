// Open-loop evaluation on a dataset split (METRICS.md "Open loop"): L2 and collision rate at
// 1/2/3 s, map Chamfer AP, detection AP, minADE/minFDE/miss rate and smoothness for any planner.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "planner/dataset.h"
#include "planner/invdriver/config.h"
#include "planner/invdriver/model.h"
#include "planner/planner.h"

namespace invd {

// One planner's output on one sample, ego frame at the sample's time (x forward, y left,
// origin at the rear axle).
struct OpenLoopPrediction {
  std::vector<Vec2> plan;  // planned rear-axle positions at 0.5, 1.0, ... 3.0 s
  // Perception and prediction; only read when `perception` is set (else their figures are
  // null): map elements with scores, agents with scores and, per agent, N_I future modes
  // (absolute ego-frame positions at the same steps as the plan).
  bool perception = false;
  std::vector<MapElement> map;
  std::vector<double> map_scores;
  std::vector<Agent> agents;
  std::vector<double> agent_scores;
  std::vector<std::vector<Polyline>> futures;
  // For drawing only: every planned mode and the chosen one.
  std::vector<std::vector<Vec2>> plan_modes;
  int chosen = 0;
};

struct OpenLoopOptions {
  std::vector<double> map_thresholds = {0.5, 1.0, 1.5};       // m, Chamfer (MapTR)
  std::vector<double> det_thresholds = {0.5, 1.0, 2.0, 4.0};  // m, centre distance (nuScenes)
  int chamfer_points = 100;      // points per polyline resampled for the Chamfer distance
  double score_threshold = 0.5;  // predicted agents matched for motion, map for smoothness
  double match_distance = 2.0;   // m, GT agent <-> prediction centre distance for motion
  double miss_distance = 2.0;    // m, minFDE above this is a miss
  EgoGeometry ego;               // the ego box placed on plans (VAD's 4.084 x 1.85 m)
};

class OpenLoopEvaluator {
 public:
  explicit OpenLoopEvaluator(const OpenLoopOptions& options = {});
  void add(const DatasetSample& gt, const OpenLoopPrediction& p);
  size_t samples() const { return samples_; }
  // Every figure by its METRICS.md name (null where it cannot be computed), plus "samples",
  // "plan_samples" (samples with a fully valid expert future), "smooth_map_gt",
  // "smooth_plan_gt". L2 in metres, collision rates as fractions, APs in [0, 1], smoothness in
  // radians per segment.
  nlohmann::json result() const;

  // One table: a row per planner (name, result()), a column per figure.
  static std::string markdown(const std::vector<std::pair<std::string, nlohmann::json>>& rows);
  static const std::vector<std::string>& figureNames();

 private:
  struct Det {
    double score;
    std::vector<uint8_t> tp;  // per threshold
  };
  OpenLoopOptions opt_;
  size_t samples_ = 0, plan_samples_ = 0, perception_samples_ = 0;
  std::vector<double> l2_sum_, l2_n_, col_hit_, col_n_;
  std::vector<std::vector<Det>> map_dets_, agent_dets_;  // per class
  std::vector<size_t> map_gts_, agent_gts_;
  double ade_sum_ = 0, fde_sum_ = 0;
  size_t motion_n_ = 0, misses_ = 0;
  double smooth_map_[2] = {0, 0}, smooth_map_gt_[2] = {0, 0};
  double smooth_plan_[2] = {0, 0}, smooth_plan_gt_[2] = {0, 0};
};

// --- pieces, exposed for tests ------------------------------------------------------------------

// n points evenly spaced along the polyline (closed: along the perimeter, back to the start).
Polyline resampleForChamfer(const Polyline& line, bool closed, int n);
// Symmetric Chamfer distance (mean of both directions' mean nearest-point distance) between the
// resampled polylines, metres.
double chamferDistance(const Polyline& a, bool a_closed, const Polyline& b, bool b_closed,
                       int n = 100);
// Exact oriented-box overlap (separating axis theorem); touching counts.
bool boxesIntersect(const Box2& a, const Box2& b);
// The ego box at each plan point: centre `rear_axle_to_centre` ahead of the rear axle, heading
// from the previous point (the origin before the first), kept when the ego hardly moves.
std::vector<Box2> egoBoxesAlong(const std::vector<Vec2>& rear_axle, const EgoGeometry& ego);
// Mean absolute heading change between consecutive segments (skipping segments < 0.1 m):
// {sum, count}.
std::pair<double, double> headingChanges(const std::vector<Vec2>& pts);
// VOC "area" AP (MapTR) and nuScenes AP (101-point, min recall / precision 0.1) from detections
// (score, tp) and the ground-truth count.
double apArea(std::vector<std::pair<double, bool>> dets, size_t num_gt);
double apNuScenes(std::vector<std::pair<double, bool>> dets, size_t num_gt);

// InVDriver output -> predictions (scores: max sigmoid over classes; class: its argmax; the
// plan: the command's mode). command (B) int64 as in ModelInput.
std::vector<OpenLoopPrediction> decodePredictions(const ModelOutput& out,
                                                  const torch::Tensor& command,
                                                  const InvDriverConfig& cfg);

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

// BEV drawing (x forward up, y left to the left): GT map grey, predicted map by class, GT agents
// white outlines, confident predicted agents green with their modes, the expert future and the
// planned modes. The title is split onto lines at double spaces.
void drawOpenLoopBev(const DatasetSample& gt, const OpenLoopPrediction& p, const std::string& title,
                     const std::string& path);

}  // namespace invd
