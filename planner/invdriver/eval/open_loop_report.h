// The files of an open-loop evaluation: open_loop.json (every figure per planner and per
// navigation command) and open_loop.md (the same as tables, and the image-swap probe).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace invd {

// A row per planner: its name and OpenLoopEvaluator::result().
using OpenLoopRows = std::vector<std::pair<std::string, nlohmann::json>>;

// The figures of the tables, by their METRICS.md names.
const std::vector<std::string>& openLoopFigureNames();
// One Markdown table: a row per planner, a column per figure (– where null; smoothness with
// the ground truth's in brackets).
std::string openLoopMarkdown(const OpenLoopRows& rows);
// The dense heads' table of OpenLoopReport::dense.
std::string denseMarkdown(const nlohmann::json& dense);

struct OpenLoopReport {
  std::string split, weights, ego_mlp_weights;
  size_t samples = 0;
  OpenLoopRows planners, by_command;
  OpenLoopRows by_situation;     // samples with a lead vehicle: the expert slows for it, or not
  bool invdriver = false;        // InVDriver was evaluated: its timing and probe are written
  double model_seconds = 0;      // InVDriver forward passes in all
  nlohmann::json image_swap;     // ImageSwapProbe::result() (camera perception)
  nlohmann::json agent_removal;  // AgentRemovalProbe::result() (ground-truth perception)
  // LeadDetection::result() of the decoder's agents ("invdriver") and of the centre heatmap's
  // peaks ("heatmap"), each null where not computed.
  nlohmann::json lead_detection;
  // With dense BEV heads: denseMetrics (iou_NAME, depth_abs_rel), samples and
  // heatmap_det_ap_agnostic (the centre heatmap's peaks as detections); null without.
  nlohmann::json dense;
  double seconds = 0;  // the whole evaluation
  // InVDriver's per-sample figures: {"split", "keys": ["SCENARIO SEED TIME", ...], "figures":
  // OpenLoopEvaluator::samplesJson()}, for intervals over samples (`ablate`); null: none.
  nlohmann::json per_sample;
};

// Writes DIR/open_loop.json, DIR/open_loop.md and, with per-sample figures,
// DIR/open_loop_samples.json.
void writeOpenLoopReport(const OpenLoopReport& report, const std::string& dir);

}  // namespace invd
