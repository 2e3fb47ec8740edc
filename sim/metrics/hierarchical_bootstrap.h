// A paired difference between two trained models with an interval that holds both the spread
// of closed-loop runs and the seed-to-seed spread of training: a hierarchical bootstrap that
// resamples training seeds, then (scenario, seed) pairs (`invdrive ablate`, Table 2).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sim/metrics/compare.h"

namespace invd {

// One trained model (one training seed) over the common (scenario, seed) pairs: per pair p a
// numerator and a denominator (1 for a plain mean; km driven for collisions per km). A NaN
// numerator is a missing value, left out of the sums.
struct SeedRuns {
  std::vector<double> num, den;
};

struct HierarchicalOptions {
  int resamples = 2000;
  std::uint64_t seed = 20240601;  // the same seed gives the same interval
  double confidence = 0.95;
  bool root = false;  // each side's statistic is sqrt(Σnum / Σden): an RMS from squares
};

struct HierarchicalResult {
  double estimate_a = 0, estimate_b = 0;  // pooled ratio Σnum / Σden over all seeds and pairs
                                          // (its root with HierarchicalOptions::root)
  double diff = 0;                        // estimate_b - estimate_a
  double ci_low = 0, ci_high = 0;         // NaN when there is nothing to resample
  int seeds_a = 0, seeds_b = 0, pairs = 0;
};

// B - A. Each resample draws |A| training seeds of A and |B| of B with replacement (separately:
// the models were trained apart), then |pairs| pairs with replacement, shared by both sides so
// that a scenario's difficulty cancels; the statistic is each side's pooled ratio over its drawn
// seeds x drawn pairs. Percentile interval. Every SeedRuns must have the same number of pairs
// (std::invalid_argument otherwise).
HierarchicalResult hierarchicalBootstrapDiff(const std::vector<SeedRuns>& a,
                                             const std::vector<SeedRuns>& b,
                                             const HierarchicalOptions& options = {});

// The pairs every run set of both sides holds (by scenario name and seed, sorted), and per side
// and training seed the figure's values on them. `figure` is a per-scenario figure of
// metricTable() (den 1), or "collisions_per_km" (num collisions, den distance_m / 1000).
struct AlignedRuns {
  std::vector<std::pair<std::string, long long>> pairs;
  std::vector<SeedRuns> a, b;
};
AlignedRuns alignRuns(const std::vector<std::vector<RunEntry>>& a,
                      const std::vector<std::vector<RunEntry>>& b, const std::string& figure);

}  // namespace invd
