// Oversampling of the rare cases in training: turn samples (command left / right), samples whose
// label brakes hard and samples whose label comes to a standstill are repeated in each epoch, so
// the planner sees them more often.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/dataset.h"
#include "planner/invdriver/train/dataset_index.h"

namespace invd {

struct Oversampling {
  int turns = 1;                    // copies per epoch of a sample whose command is left or right
  int braking = 1;                  // copies per epoch of a sample whose label brakes (see below)
  double braking_speed_drop = 3.0;  // m/s: label speed over its last 0.5 s below the current
  // Copies of a sample whose label ends standing while the ego still moves: where a plan that
  // keeps creeping behind a stopped car is wrong by centimetres per step, which the loss of one
  // sample among many hardly sees.
  int stopping = 1;
  bool active() const { return turns > 1 || braking > 1 || stopping > 1; }
};

// True when the sample's label (ego_future, valid throughout) ends at least `speed_drop` m/s
// below the sample's speed.
bool labelBrakes(const DatasetSample& sample, double speed_drop);

// True when the sample moves at kStoppingSpeed or more and its label (valid throughout) moves less
// than kStoppingSpeed * 0.5 s over its last 0.5 s.
constexpr double kStoppingSpeed = 0.5;  // m/s
bool labelStops(const DatasetSample& sample);

// Copies of a sample per epoch under `o` (the largest of the factors that apply, else 1).
int copiesOf(const DatasetSample& sample, const Oversampling& o);

struct SamplePool {
  std::vector<size_t> indices;  // dataset indices, each repeated copiesOf times, ascending
  size_t turn_samples = 0, braking_samples = 0, stopping_samples = 0;
};
SamplePool oversampledPool(const ShardDataset& data, const Oversampling& o);

// A permutation of `pool` that depends only on (seed, epoch), the same on every platform.
std::vector<size_t> shuffledPool(const std::vector<size_t>& pool, uint64_t seed, uint64_t epoch);

}  // namespace invd
