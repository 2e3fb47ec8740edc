// The trunk's BEV features of a dataset split, computed once and read back while the decoders,
// motion and planning train on them (no JPEG decoded, no backbone run). One file: a header, then
// each sample's (d, Hb, Wb) features as fp16, in the split's index order (ShardDataset).
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/train/dataset_index.h"

namespace invd {

struct BevCacheOptions {
  std::string weights;   // a camera checkpoint (the trunk)
  std::string data_dir;  // the split, DIR/shards/*.shard
  std::string out;       // the cache file
  int threads = 2;
  int batch_size = 4;
  bool quiet = false;  // no progress lines
  // Polled before every batch: a nonzero value (a signal number) stops the run, leaves any
  // earlier cache file as it was and keeps the samples done in OUT.partial. Unset: never.
  std::function<int()> stop_signal;
};

// Runs the checkpoint's camera perception up to the BEV on every sample of the split and
// writes the cache atomically (a failed or stopped run leaves an earlier file as it was). A run
// goes on from the whole batches a stopped or killed one left in OUT.partial when that file is
// of the same split, checkpoint and shape; at the same batch size the cache is then the
// uninterrupted run's, byte for byte.
// Returns 0, 1 on bad inputs (message on stderr naming the file), or 128 + the signal that
// stop_signal returned.
int writeBevCache(const BevCacheOptions& options);

// Identifies a split: its shards' file names and sample counts, in index order (FNV-1a).
uint64_t splitFingerprint(const ShardDataset& data);

class BevCache {
 public:
  // Throws std::runtime_error naming `path` for a bad magic or version, a short file, or a cache
  // of another split (splitFingerprint) or of other BEV dimensions than the config's.
  BevCache(const std::string& path, const ShardDataset& data, const InvDriverConfig& config);
  // (B, d, Hb, Wb) float32 features of the split's samples `indices`.
  torch::Tensor read(const std::vector<size_t>& indices) const;
  const std::string& path() const { return path_; }
  // FNV-1a of the bytes of the checkpoint the features came from.
  uint64_t weightsFingerprint() const { return weights_fingerprint_; }

 private:
  std::string path_;
  int64_t d_ = 0, h_ = 0, w_ = 0;
  uint64_t samples_ = 0, weights_fingerprint_ = 0;
};

}  // namespace invd
