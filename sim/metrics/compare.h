// Paired comparison of two result sets for `invdrive compare`: scenarios paired by name and
// seed, per figure means, mean paired difference B - A with a bootstrap interval, wins/losses.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace invd {

// One scenario of one side: its figures as toJson writes them (merge toTimingJson in to
// compare planner_ms_*). Booleans count as 0/1; null or missing values leave the pair out.
struct RunEntry {
  std::string name;
  long long seed = 0;
  nlohmann::json metrics;
  std::string failure;  // a failed run: "kind: message" (its metrics score it 0); "" when ok
};

struct CompareOptions {
  std::string label_a = "A", label_b = "B";
  int resamples = 2000;
  std::uint64_t seed = 20240601;  // every figure restarts the generator from this seed
  double confidence = 0.95;
  double tie_eps = 1e-9;  // |B - A| below this is a tie
};

// Uniform in [0, n) from raw mt19937_64 output by rejection (platform independent).
std::uint64_t uniformIndex(std::mt19937_64& rng, std::uint64_t n);

// Percentile bootstrap interval of the mean of d (quantiles by linear interpolation over the
// sorted resample means). Empty d gives NaNs.
std::pair<double, double> bootstrapMeanInterval(const std::vector<double>& d, int resamples,
                                                std::uint64_t seed, double confidence);

// Figures in metricNames() order, those with at least one pair. Shape:
// {label_a, label_b, pairs, unpaired_a: [{name, seed}], unpaired_b, duplicates_a, duplicates_b,
//  failed_a: [{name, seed, failure}], failed_b,
//  resamples, seed, confidence, figures: [{name, lower_is_better, n, mean_a, mean_b, mean_diff,
//  ci_low, ci_high, wins, losses, ties}]}; wins/losses are B's (lower is better for collisions,
// off-road, red lights, oscillation and planner time). Duplicate (name, seed): first one kept.
nlohmann::json compareRuns(const std::vector<RunEntry>& a, const std::vector<RunEntry>& b,
                           const CompareOptions& options = {});

// A Markdown table of compareRuns' result.
std::string compareMarkdown(const nlohmann::json& comparison);

}  // namespace invd
