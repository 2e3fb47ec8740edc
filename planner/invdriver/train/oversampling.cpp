#include "planner/invdriver/train/oversampling.h"

#include <algorithm>
#include <random>

namespace invd {

namespace {

// The label's speed over its last 0.5 s, or a negative value when some step is invalid.
double labelEndSpeed(const DatasetSample& s) {
  const size_t n = s.ego_future.size();
  if (n < 2 || s.ego_future_valid.size() != n) return -1;
  if (std::any_of(s.ego_future_valid.begin(), s.ego_future_valid.end(),
                  [](uint8_t v) { return v == 0; }))
    return -1;
  return (s.ego_future[n - 1] - s.ego_future[n - 2]).norm() / 0.5;
}

}  // namespace

bool labelBrakes(const DatasetSample& s, double speed_drop) {
  const double end_speed = labelEndSpeed(s);
  return end_speed >= 0 && s.speed - end_speed >= speed_drop;
}

bool labelStops(const DatasetSample& s) {
  const double end_speed = labelEndSpeed(s);
  return end_speed >= 0 && end_speed < kStoppingSpeed && s.speed >= kStoppingSpeed;
}

int copiesOf(const DatasetSample& s, const Oversampling& o) {
  int copies = 1;
  if (s.command != Command::straight) copies = std::max(copies, o.turns);
  if (o.braking > 1 && labelBrakes(s, o.braking_speed_drop)) copies = std::max(copies, o.braking);
  if (o.stopping > 1 && labelStops(s)) copies = std::max(copies, o.stopping);
  return copies;
}

SamplePool oversampledPool(const ShardDataset& data, const Oversampling& o) {
  SamplePool pool;
  pool.indices.reserve(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    const SampleHandle h = data.get(i);
    const DatasetSample& s = *h.sample;
    if (s.command != Command::straight) ++pool.turn_samples;
    if (labelBrakes(s, o.braking_speed_drop)) ++pool.braking_samples;
    if (labelStops(s)) ++pool.stopping_samples;
    pool.indices.insert(pool.indices.end(), size_t(copiesOf(s, o)), i);
  }
  return pool;
}

std::vector<size_t> shuffledPool(const std::vector<size_t>& pool, uint64_t seed, uint64_t epoch) {
  // The same seeding as ShardDataset::epochOrder, so a pool without copies shuffles alike.
  std::mt19937_64 rng(mixSeed(seed ^ mixSeed(epoch + 1)));
  std::vector<size_t> order = pool;
  shuffleIndices(order, rng);
  return order;
}

}  // namespace invd
