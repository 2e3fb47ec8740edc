#include "planner/invdriver/train/dataset_index.h"

#include <iostream>
#include <numeric>
#include <stdexcept>

namespace invd {
namespace {
constexpr size_t kCacheShards = 4;
}

uint64_t mixSeed(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

uint64_t drawIndex(std::mt19937_64& rng, uint64_t n) {
  if (n == 0) throw std::invalid_argument("drawIndex: n must be positive");
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // values >= limit would bias the draw
  uint64_t v;
  do {
    v = rng();
  } while (v >= limit);
  return v % n;
}

void shuffleIndices(std::vector<size_t>& v, std::mt19937_64& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[size_t(drawIndex(rng, i))]);
}

ShardDataset::ShardDataset(const std::string& dir, bool preload) : preload_(preload) {
  for (const auto& path : listShards(dir)) {
    try {
      auto s = std::make_shared<const Shard>(readShard(path));
      const size_t id = paths_.size();
      paths_.push_back(path);
      shard_members_.emplace_back();
      for (size_t j = 0; j < s->samples.size(); ++j) {
        shard_members_.back().push_back(index_.size());
        index_.emplace_back(id, j);
      }
      if (preload_) shards_.push_back(std::move(s));
    } catch (const std::exception& e) {
      skipped_.push_back(e.what());
      std::cerr << "warning: skipping shard: " << e.what() << "\n";
    }
  }
}

std::shared_ptr<const Shard> ShardDataset::shard(size_t s) const {
  if (preload_) return shards_.at(s);
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if (it->first == s) {
      cache_.splice(cache_.begin(), cache_, it);
      return cache_.front().second;
    }
  // It validated at construction; a shard changed on disk since then throws ShardError here.
  auto loaded = std::make_shared<const Shard>(readShard(paths_.at(s)));
  cache_.emplace_front(s, loaded);
  if (cache_.size() > kCacheShards) cache_.pop_back();
  return loaded;
}

SampleHandle ShardDataset::get(size_t index) const {
  const auto [s, j] = index_.at(index);
  SampleHandle h;
  h.shard = shard(s);
  if (j >= h.shard->samples.size())
    throw ShardError(paths_[s] + ": changed on disk since the dataset was indexed");
  h.sample = &h.shard->samples[j];
  return h;
}

std::vector<size_t> ShardDataset::epochOrder(uint64_t seed, uint64_t epoch) const {
  std::mt19937_64 rng(mixSeed(seed ^ mixSeed(epoch + 1)));
  if (preload_) {
    std::vector<size_t> order(index_.size());
    std::iota(order.begin(), order.end(), size_t(0));
    shuffleIndices(order, rng);
    return order;
  }
  std::vector<size_t> shards(paths_.size());
  std::iota(shards.begin(), shards.end(), size_t(0));
  shuffleIndices(shards, rng);
  std::vector<size_t> order;
  order.reserve(index_.size());
  for (size_t s : shards) {
    std::vector<size_t> members = shard_members_[s];
    shuffleIndices(members, rng);
    order.insert(order.end(), members.begin(), members.end());
  }
  return order;
}

std::vector<size_t> ShardDataset::evenSubset(size_t n) const {
  std::vector<size_t> out;
  const size_t total = index_.size();
  if (n >= total) {
    out.resize(total);
    std::iota(out.begin(), out.end(), size_t(0));
    return out;
  }
  for (size_t i = 0; i < n; ++i) out.push_back(i * total / n);
  return out;
}

}  // namespace invd
