#include "planner/invdriver/train/oversampling.h"

#include <algorithm>
#include <random>

namespace invd {

bool labelBrakes(const DatasetSample& s, double speed_drop) {
  const size_t n = s.ego_future.size();
  if (n < 2 || s.ego_future_valid.size() != n) return false;
  if (std::any_of(s.ego_future_valid.begin(), s.ego_future_valid.end(),
                  [](uint8_t v) { return v == 0; }))
    return false;
  const double end_speed = (s.ego_future[n - 1] - s.ego_future[n - 2]).norm() / 0.5;
  return s.speed - end_speed >= speed_drop;
}

int copiesOf(const DatasetSample& s, const Oversampling& o) {
  int copies = 1;
  if (s.command != Command::straight) copies = std::max(copies, o.turns);
  if (o.braking > 1 && labelBrakes(s, o.braking_speed_drop)) copies = std::max(copies, o.braking);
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
