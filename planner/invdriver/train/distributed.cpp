#include "planner/invdriver/train/distributed.h"

#include <torch/torch.h>

#include <cstdlib>
#include <stdexcept>
#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

namespace invd {
namespace {

// An integer environment variable, or `fallback` when unset; throws naming it when malformed.
int envInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  if (*end != '\0' || x < 0 || x > 1 << 20)
    throw std::invalid_argument(std::string(name) + "='" + v + "' is not a non-negative integer");
  return int(x);
}

std::string envString(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

}  // namespace

DistributedOptions distributedFromEnvironment() {
  DistributedOptions o;
  const bool torchrun = std::getenv("RANK") && std::getenv("WORLD_SIZE");
  const bool slurm = std::getenv("SLURM_PROCID") && std::getenv("SLURM_NTASKS");
  if (!torchrun && !slurm)
    throw std::invalid_argument(
        "--dist: set RANK and WORLD_SIZE (and MASTER_ADDR, MASTER_PORT), as torchrun does, or "
        "run under srun (SLURM_PROCID, SLURM_NTASKS), e.g. through tools/slurm/train");
  o.rank = torchrun ? envInt("RANK", 0) : envInt("SLURM_PROCID", 0);
  o.world_size = torchrun ? envInt("WORLD_SIZE", 1) : envInt("SLURM_NTASKS", 1);
  if (o.world_size < 1 || o.rank >= o.world_size)
    throw std::invalid_argument("--dist: rank " + std::to_string(o.rank) + " of world size " +
                                std::to_string(o.world_size));
  o.master_addr = envString("MASTER_ADDR", o.master_addr);
  o.master_port = envInt("MASTER_PORT", o.master_port);
  o.timeout_s = envInt("INVD_DIST_TIMEOUT", int(o.timeout_s));
  return o;
}

struct TrainingGroup::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
  int rank = 0, size = 1;
  std::string who;  // "rank R of N", for messages
};

namespace {

// Runs a collective and waits; a failure (a peer died, a timeout) names this rank.
void await(const c10::intrusive_ptr<c10d::Work>& work, const std::string& who, const char* what) {
  try {
    work->wait();
  } catch (const std::exception& e) {
    throw std::runtime_error(who + ": " + what +
                             " failed (another rank died or stopped): " + e.what());
  }
}

}  // namespace

TrainingGroup::TrainingGroup(const DistributedOptions& o) : impl_(std::make_unique<Impl>()) {
  impl_->rank = o.rank;
  impl_->size = o.world_size;
  impl_->who = "rank " + std::to_string(o.rank) + " of " + std::to_string(o.world_size);
  const auto timeout = std::chrono::milliseconds(int64_t(o.timeout_s * 1000));
  try {
    if (!o.file_store.empty()) {
      impl_->store = c10::make_intrusive<c10d::FileStore>(o.file_store, o.world_size);
    } else {
      c10d::TCPStoreOptions so;
      so.port = uint16_t(o.master_port);
      so.isServer = o.rank == 0;
      so.numWorkers = size_t(o.world_size);
      so.timeout = timeout;
      impl_->store = c10::make_intrusive<c10d::TCPStore>(o.master_addr, so);
    }
    impl_->store->setTimeout(timeout);
    auto options = c10d::ProcessGroupGloo::Options::create(timeout);
    const char* iface = std::getenv("GLOO_SOCKET_IFNAME");
    options->devices.push_back(iface && *iface
                                   ? c10d::ProcessGroupGloo::createDeviceForInterface(iface)
                               : o.master_addr == "127.0.0.1" || o.master_addr == "localhost"
                                   ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                   : c10d::ProcessGroupGloo::createDefaultDevice());
    options->threads = 1;
    impl_->group =
        c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, o.rank, o.world_size, options);
  } catch (const std::exception& e) {
    throw std::runtime_error(impl_->who + ": cannot join the training group (" +
                             (o.file_store.empty()
                                  ? o.master_addr + ":" + std::to_string(o.master_port)
                                  : o.file_store) +
                             "): " + e.what());
  }
}

TrainingGroup::~TrainingGroup() = default;

int TrainingGroup::rank() const { return impl_->rank; }
int TrainingGroup::size() const { return impl_->size; }

void TrainingGroup::broadcastFromRankZero(const std::vector<at::Tensor>& tensors) {
  torch::NoGradGuard no_grad;
  for (const auto& t : tensors) {
    std::vector<at::Tensor> one{t.detach().contiguous()};
    c10d::BroadcastOptions bo;
    bo.rootRank = 0;
    await(impl_->group->broadcast(one, bo), impl_->who, "parameter broadcast");
    if (!one[0].is_same(t)) t.detach().copy_(one[0]);
  }
}

void TrainingGroup::averageGradients(const std::vector<at::Tensor>& parameters) {
  torch::NoGradGuard no_grad;
  std::vector<at::Tensor> grads;
  for (const auto& p : parameters)
    grads.push_back(p.grad().defined() ? p.grad().reshape({-1}) : torch::zeros({p.numel()}));
  std::vector<at::Tensor> flat{torch::cat(grads)};
  await(impl_->group->allreduce(flat), impl_->who, "gradient all-reduce");
  flat[0].div_(double(impl_->size));
  int64_t at = 0;
  for (const auto& p : parameters) {
    const int64_t n = p.numel();
    if (p.grad().defined()) p.mutable_grad().copy_(flat[0].narrow(0, at, n).view_as(p));
    at += n;
  }
}

int64_t TrainingGroup::sum(int64_t vote) {
  std::vector<at::Tensor> t{torch::full({1}, vote, torch::kLong)};
  await(impl_->group->allreduce(t), impl_->who, "stop vote");
  return t[0].item<int64_t>();
}

}  // namespace invd
