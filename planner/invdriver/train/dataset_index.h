// A dataset split as an indexed list of (shard, sample) pairs: validated shards (bad ones skipped
// with a warning), in memory or streamed, with per-epoch shuffles identical on every platform.
#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "planner/dataset.h"

namespace invd {

// A sample with its shard kept alive (streamed shards may leave the cache meanwhile).
struct SampleHandle {
  std::shared_ptr<const Shard> shard;
  const DatasetSample* sample = nullptr;
  std::pair<const Shard*, const DatasetSample*> ref() const { return {shard.get(), sample}; }
};

class ShardDataset {
 public:
  // Reads every DIR/shards/*.shard once (readShard checks magic, version and CRC); a shard that
  // fails is reported on stderr and skipped. preload keeps all shards (JPEG bytes included) in
  // memory; otherwise only the index is kept and shards are re-read on demand (a small cache).
  explicit ShardDataset(const std::string& dir, bool preload = true);

  size_t size() const { return index_.size(); }
  size_t numShards() const { return paths_.size(); }
  bool preloaded() const { return preload_; }
  const std::vector<std::string>& shardPaths() const { return paths_; }
  // "path: reason" for every shard skipped at load.
  const std::vector<std::string>& skipped() const { return skipped_; }
  // Shard index and sample index within it of a global index.
  std::pair<size_t, size_t> locate(size_t index) const { return index_.at(index); }

  SampleHandle get(size_t index) const;

  // A permutation of [0, size) that depends only on (seed, epoch). Streaming datasets shuffle
  // shard order and then samples inside each shard, so consecutive reads share shards.
  std::vector<size_t> epochOrder(uint64_t seed, uint64_t epoch) const;
  // n indices spread evenly over the split (all if n >= size), ascending: fixed eval subsets.
  std::vector<size_t> evenSubset(size_t n) const;

 private:
  std::shared_ptr<const Shard> shard(size_t s) const;

  bool preload_;
  std::vector<std::string> paths_;
  std::vector<std::string> skipped_;
  std::vector<std::pair<size_t, size_t>> index_;
  std::vector<std::vector<size_t>> shard_members_;
  std::vector<std::shared_ptr<const Shard>> shards_;  // preload only
  mutable std::mutex mutex_;
  // streaming only, most recently used first
  mutable std::list<std::pair<size_t, std::shared_ptr<const Shard>>> cache_;
};

// Uniform integer in [0, n) by rejection sampling on the raw 64-bit output (identical on every
// standard library, unlike std::uniform_int_distribution). n > 0.
uint64_t drawIndex(std::mt19937_64& rng, uint64_t n);
// Fisher-Yates with drawIndex.
void shuffleIndices(std::vector<size_t>& v, std::mt19937_64& rng);
// SplitMix64 finaliser, to derive independent seeds.
uint64_t mixSeed(uint64_t x);

}  // namespace invd
