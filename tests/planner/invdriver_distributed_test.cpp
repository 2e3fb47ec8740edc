// Data-parallel training (planner/invdriver/train/distributed.h) on two processes of this machine,
// meeting through a FileStore in a temporary folder: after k steps two ranks of batch b hold the
// parameters that one process of batch 2b reaches on the same samples, and the ranks' shares of
// an epoch are disjoint and cover it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <torch/torch.h>
#include <unistd.h>

#include <csignal>
#include <functional>
#include <set>

#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/train/distributed.h"
#include "planner/invdriver/train/train.h"
#include "tests/planner/invdriver_synthetic.h"

namespace invd {
namespace {
using namespace synthetic;

TEST(Distributed, RanksShareEveryEpochWithoutOverlap) {
  const int batch = 3, world = 2, epoch = 24;  // four global batches of 6
  std::set<uint64_t> seen;
  for (int step = 0; step < epoch / (batch * world); ++step)
    for (int rank = 0; rank < world; ++rank)
      for (int j = 0; j < batch; ++j)
        EXPECT_TRUE(seen.insert(globalSampleIndex(step, j, batch, rank, world)).second)
            << "step " << step << " rank " << rank << " entry " << j << " drawn twice";
  EXPECT_EQ(seen.size(), size_t(epoch));
  EXPECT_EQ(*seen.rbegin(), uint64_t(epoch - 1));
  // One rank of batch 2b draws what the two ranks of batch b draw, in the same order.
  for (int step = 0; step < 4; ++step)
    for (int j = 0; j < 2 * batch; ++j)
      EXPECT_EQ(globalSampleIndex(step, j, 2 * batch, 0, 1),
                globalSampleIndex(step, j % batch, batch, j / batch, world));
}

TrainOptions egoMlpOptions(const std::string& dir) {
  TrainOptions o;
  o.ego_mlp = true;
  o.data_dir = dir + "/data";
  o.steps = 6;
  o.lr = 1e-3;
  o.warmup_steps = 0;
  o.threads = 1;
  o.seed = 3;
  o.quiet = true;
  o.checkpoint_minutes = 0;
  o.eval_every = 0;
  return o;
}

// 16 samples whose futures are all valid (the loss is a plain mean over the batch) in dir/data.
void writeSixteenSamples(const std::string& dir) {
  Shard sh;
  sh.scenario = "d";
  sh.map = "maps/synthetic.net.xml";
  sh.rig = syntheticRig(32, 18);
  for (int k = 0; k < 16; ++k) {
    DatasetSample s = syntheticSample(k, 32, 18);
    s.ego_future_valid.assign(s.ego_future.size(), 1);
    sh.samples.push_back(s);
  }
  std::filesystem::create_directories(dir + "/data/shards");
  writeShard(sh, dir + "/data/shards/d.shard");
}

// Forks `n` ranks, each running child(rank) and exiting with what it returns (1 if it throws).
// The ranks fork before this process runs any LibTorch op (OpenMP does not survive fork).
std::vector<pid_t> forkRanks(int n, const std::function<int(int)>& child) {
  std::vector<pid_t> ranks;
  for (int r = 0; r < n; ++r) {
    const pid_t pid = fork();
    if (pid != 0) {
      ranks.push_back(pid);
      continue;
    }
    int rc = 1;
    try {
      rc = child(r);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rank %d: %s\n", r, e.what());
    }
    _exit(rc);
  }
  return ranks;
}

DistributedOptions rankOptions(int rank, const std::string& store, double timeout_s) {
  DistributedOptions d;
  d.rank = rank;
  d.world_size = 2;
  d.file_store = store;
  d.timeout_s = timeout_s;
  return d;
}

// Forks two ranks of batch 2 that train into dir/two-ranks.pt, each once per entry of `runs`
// (a stop_after_steps, -1 for none; every run after the first resumes), each run meeting
// through its own FileStore.
std::vector<pid_t> forkTwoRanks(const std::string& dir, const std::vector<int>& runs) {
  return forkRanks(2, [&](int r) {
    for (size_t k = 0; k < runs.size(); ++k) {
      TrainingGroup group(rankOptions(r, dir + "/store-" + std::to_string(k), 60));
      TrainOptions o = egoMlpOptions(dir);
      o.batch_size = 2;
      o.group = &group;
      o.out = dir + "/two-ranks.pt";
      o.resume = k > 0;
      o.stop_after_steps = runs[k];
      TrainSummary sum;
      if (const int rc = train(o, &sum); rc != 0) return rc;
      if (runs[k] >= 0 && sum.step != runs[k]) return 3;  // it did stop there
    }
    return 0;
  });
}

// Waits for the ranks; then the largest difference between the parameters of dir/one-process.pt
// and dir/two-ranks.pt must be below 1e-5 of the largest parameter, and training must have
// moved them.
void expectRanksEqualOneProcess(const std::string& dir, const std::vector<pid_t>& ranks) {
  for (const pid_t pid : ranks) {
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a rank failed";
  }
  ASSERT_TRUE(std::filesystem::exists(dir + "/two-ranks.pt"));
  EgoMlp a = loadEgoMlp(dir + "/one-process.pt"), b = loadEgoMlp(dir + "/two-ranks.pt");
  const auto pa = a->parameters(), pb = b->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  double diff = 0, scale = 0, moved = 0;
  for (size_t i = 0; i < pa.size(); ++i) {
    diff = std::max(diff, (pa[i] - pb[i]).abs().max().item<double>());
    scale = std::max(scale, pa[i].abs().max().item<double>());
  }
  torch::manual_seed(3);
  EgoMlp seeded;
  const auto p0 = seeded->parameters();
  for (size_t i = 0; i < pa.size(); ++i)
    moved = std::max(moved, (pa[i] - p0[i]).abs().max().item<double>());
  EXPECT_LT(diff, 1e-5 * scale) << "max |difference| " << diff << ", max |parameter| " << scale;
  EXPECT_GT(moved, 1e-4) << "training did not move the parameters";
}

void trainOneProcessOfBatchFour(const std::string& dir) {
  TrainOptions one = egoMlpOptions(dir);
  one.batch_size = 4;
  one.out = dir + "/one-process.pt";
  ASSERT_EQ(train(one), 0);
}

TEST(Distributed, TwoRanksOfBatchBEqualOneProcessOfBatch2B) {
  const std::string dir = tempDir("distributed");
  writeSixteenSamples(dir);
  const auto ranks = forkTwoRanks(dir, {-1});
  trainOneProcessOfBatchFour(dir);
  expectRanksEqualOneProcess(dir, ranks);
  std::filesystem::remove_all(dir);
}

// Two ranks stopped after 3 of 6 steps and resumed (a new group, as after a requeue) end where
// one uninterrupted process does: the resume restores every rank.
TEST(Distributed, TwoRanksStoppedAndResumedContinueTheSameRun) {
  const std::string dir = tempDir("distributed_resume");
  writeSixteenSamples(dir);
  const auto ranks = forkTwoRanks(dir, {3, -1});
  trainOneProcessOfBatchFour(dir);
  expectRanksEqualOneProcess(dir, ranks);
  std::filesystem::remove_all(dir);
}

// A rank that dies once it has joined makes the other fail with an error, within the timeout,
// instead of waiting for it forever.
TEST(Distributed, ARankThatDiesEndsTheOtherWithAnError) {
  const std::string dir = tempDir("distributed_dead");
  writeSixteenSamples(dir);
  const auto ranks = forkRanks(2, [&](int r) {
    TrainingGroup group(rankOptions(r, dir + "/store", 20));
    if (r == 1) _exit(0);  // gone before the first collective
    TrainOptions o = egoMlpOptions(dir);
    o.batch_size = 2;
    o.group = &group;
    o.out = dir + "/dead.pt";
    return train(o) == 0 ? 0 : 3;
  });
  int status = 0;
  bool ended = false;
  for (int tenth = 0; tenth < 900 && !ended; ++tenth) {  // 90 s at most
    ended = waitpid(ranks[0], &status, WNOHANG) == ranks[0];
    if (!ended) usleep(100000);
  }
  if (!ended) kill(ranks[0], SIGKILL);
  waitpid(ranks[1], nullptr, 0);
  ASSERT_TRUE(ended) << "rank 0 still waits for the dead rank after 90 s";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << "rank 0 did not fail";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace invd
