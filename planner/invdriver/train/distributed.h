// Data-parallel training over torch.distributed's Gloo backend (c10d): the ranks of one training
// run and the three collectives it needs (parameters from rank 0, averaged gradients, a stop vote).
// The c10d and Gloo headers stay in distributed.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace at {
class Tensor;
}

namespace invd {

struct DistributedOptions {
  int rank = 0;
  int world_size = 1;
  std::string master_addr = "127.0.0.1";  // rank 0's host: it serves the TCP rendezvous store
  int master_port = 29500;
  std::string file_store;  // non-empty: rendezvous through this file (shared filesystem) instead
  double timeout_s = 120;  // a collective that waits longer fails (a rank died or hangs)
};

// From the environment, as torchrun sets it (RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT) or as
// Slurm does (SLURM_PROCID, SLURM_NTASKS; MASTER_ADDR and MASTER_PORT from tools/slurm/train,
// which takes the first host of SLURM_JOB_NODELIST). INVD_DIST_TIMEOUT (s) overrides the timeout.
// Throws std::invalid_argument naming the variable that is missing or malformed.
DistributedOptions distributedFromEnvironment();

class TrainingGroup {
 public:
  // Connects to the other ranks; returns once every rank has joined (or throws after timeout_s).
  explicit TrainingGroup(const DistributedOptions& options);
  ~TrainingGroup();
  TrainingGroup(const TrainingGroup&) = delete;
  TrainingGroup& operator=(const TrainingGroup&) = delete;

  int rank() const;
  int size() const;
  // Every rank's tensors take rank 0's values (in place).
  void broadcastFromRankZero(const std::vector<at::Tensor>& tensors);
  // Each parameter's gradient becomes the mean over the ranks (one flat all-reduce).
  void averageGradients(const std::vector<at::Tensor>& parameters);
  // The sum over ranks of `vote`: every rank gets the same answer.
  int64_t sum(int64_t vote);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The sample a rank trains on: entry `j` of its batch of `batch` at `step`, out of the global
// order (the epochs' shuffles) that every rank shares. The ranks' shares of one global batch
// (batch x world_size) are disjoint and consecutive, so world_size ranks of batch b see what one
// process of batch b x world_size sees.
inline uint64_t globalSampleIndex(int step, int j, int batch, int rank, int world_size) {
  return (uint64_t(step) * uint64_t(world_size) + uint64_t(rank)) * uint64_t(batch) + uint64_t(j);
}

}  // namespace invd
