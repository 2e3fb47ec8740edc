// The invdrive subcommands; each returns the process exit code (2 = bad input).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "planner/invdriver/model/config.h"
#include "planner/mixture.h"
#include "planner/planner_factory.h"
#include "render/scene_renderer.h"
#include "sim/loop/config.h"
#include "sim/world/camera_rig.h"
#include "tools/suite/run_one.h"
#include "tools/suite/suite_jobs.h"
#include "tools/suite/suite_runner.h"

namespace CLI {
class App;
}

namespace invd {

struct RunArgs {
  std::string target;  // scenario or suite YAML
  std::string planner = "idm";
  std::string out;
  std::string loop_config;
  std::string loop_config_sha256;  // run-one: the loop config file must have this hash
  int workers = 1;
  int seed = -1;  // overrides every seed when >= 0
  bool resume = false;
  bool log = false;
  bool video = false;
  int video_every = 1;
  int width = CameraRig::kDefaultWidth, height = CameraRig::kDefaultHeight;  // camera images
  std::string weights;                                                       // learned planners
  int threads = 0;    // torch threads of a learned planner; 0: cores / workers
  std::string shard;  // "I/N": run the I-th of N slices of the suite (shards.h)
};

struct TrainArgs {
  std::string config = "planner/configs/cpu.yaml", data, eval, out;
  std::string init;                     // start from these weights (fine-tuning)
  std::vector<std::string> init_parts;  // or from the fitting tensors of these checkpoints
  std::string prior_from;               // ego-MLP checkpoint for a plan_prior model's prior
  std::string bev_cache;  // the trunk's cached BEV features of --data (cache-features)
  bool resume = false, ego_mlp = false;
  int threads = 2, seed = 0, batch = 2, steps = 3000, warmup = 200, stage1_steps = 0;
  int oversample_turns = 1, oversample_braking = 1, oversample_stopping = 1;  // of rare samples
  int eval_every = 500;
  double lr = 2e-4, time_budget = 0, checkpoint_minutes = 5;
  bool dist = false;  // one rank of a data-parallel run (planner/invdriver/train/distributed.h)
  std::string dist_store;  // with dist: rendezvous through this file instead of MASTER_ADDR
};

// invdrive checkpoint-config: a checkpoint's config shown, or written again with KEY=VALUE
// overrides (JSON values; nested keys as loss.depth) that leave its architecture alone.
struct CheckpointConfigArgs {
  std::string weights, out;
  std::vector<std::string> set;
};
int cmdCheckpointConfig(const CheckpointConfigArgs& args);

struct EvalArgs {
  std::string weights, ego_mlp_weights, data, out;
  int threads = 2, max_samples = -1;
};

// The planner factory (planner/planner_factory.h) with this program's learned planners and
// Python planners (python:MODULE:CALLABLE); plannerNames() there lists the built-in names.
std::unique_ptr<Planner> makePlanner(const std::string& name, const std::string& weights,
                                     const CameraRig& rig, int threads);
// Loads the planner's weights once, before a suite starts: throws ConfigError with one line
// naming the file and why it is not a checkpoint of that planner (no LibTorch stack trace).
void checkWeights(const std::string& planner, const std::string& weights, const CameraRig& rig);
int cmdTrain(const TrainArgs& args);
InvDriverConfig loadInvDriverConfig(const std::string& path);
int cmdEval(const EvalArgs& args);

// invdrive cache-features: a camera checkpoint's BEV features of a split, for training the
// decoders, motion and planning on them (planner/invdriver/train/bev_cache.h).
struct CacheFeaturesArgs {
  std::string weights, data, out;
  int threads = 2, batch = 4;
};
int cmdCacheFeatures(const CacheFeaturesArgs& args);

struct DatasetArgs {
  std::string target;  // suite (dataset) or scenario (dataset-one)
  std::string out;
  int workers = 1, seed = -1;
  int width = CameraRig::kDefaultWidth, height = CameraRig::kDefaultHeight;
  bool resume = false;
  // On-policy data (DAgger): the learner drives in a mixture with the teacher, who labels.
  std::string drive;  // empty: sumo-expert rollouts, the expert's future as the label
  std::string weights;
  std::string teacher = "idm";
  double beta = 0.5;
  double perturb = 0;  // perturbations (ChauffeurNet), with any driver
  int threads = 1;
  std::string shard;  // "I/N": collect the I-th of N slices of the suite
  // No camera images in the samples (nothing is rendered): data for planners that do not read
  // images (ground-truth perception, the ego-MLP); much faster to collect.
  bool no_images = false;
};

LoopConfig loopConfigFrom(const std::string& path);

// Loads and checks a scenario or suite (networks, routes, lanes, events) and the configs
// without running anything: 0 when valid, 2 with the reason otherwise.
int cmdCheck(const std::string& target, const std::string& loop_config,
             const std::string& model_config);
int cmdRun(const RunArgs& args, const std::string& program);
// Renders one moment of a scenario (sumo-expert up to `at`): six PNGs, the BEV PNG, rig.json.
int cmdRender(const std::string& scenario, double at, int seed, int width, int height,
              const std::string& out);
int cmdRunOne(const RunArgs& args);
// A Markdown table of the suite aggregates of several results.json files, one row each.
int cmdTable(const std::vector<std::string>& results);
int cmdCompare(const std::string& a, const std::string& b, const std::string& out);

// compare (tools/compare_command.cpp): two results.json files, or SUITE --a X --b Y, where a
// side is a planner name or a checkpoint (W.pt, invdriver:W, ego-mlp:W); both run into OUT/a
// and OUT/b (resumed), then compared into OUT.
struct CompareArgs {
  std::vector<std::string> inputs;  // A/results.json B/results.json, or one SUITE
  std::string a, b, out, loop_config;
  int workers = 1, threads = 0;
  int width = CameraRig::kDefaultWidth, height = CameraRig::kDefaultHeight;
  bool video = false;
};
struct CompareSide {
  std::string planner, weights, label;
};
CLI::App* addCompareCommand(CLI::App& app, CompareArgs& args);
int cmdCompare(const CompareArgs& args, const std::string& program);
// Every row x training seed of an ablation file (tools/ablate_config.h): train, open loop,
// closed loop, each resumable; OUT/table2.{md,json,png} and OUT/report.html. dry_run: check
// the file, rows and suite, and list each step as done or to do, running nothing.
int cmdAblate(const std::string& file, const std::string& out, const std::string& program,
              bool dry_run = false);
// Writes dir/report.html (tools/report/html_report.h) and logs its path; a failure is logged only.
void logRunPage(const std::string& dir);
// Merges the outputs of `run --shard` (or `dataset --shard`) into one suite result (dataset) in
// out: 0, or 2 naming what is missing, duplicated or of another run.
int cmdMerge(const std::vector<std::string>& dirs, const std::string& out);
// Cuts jobs to the shard `spec` names (all of them when empty) and writes out/shard.json.
std::vector<SuiteJob> selectShard(const std::vector<SuiteJob>& jobs, const std::string& spec,
                                  const std::string& suite, const nlohmann::json& provenance,
                                  const std::string& out);
int cmdDataset(const DatasetArgs& args, const std::string& program);
// The on-policy planner of a dataset command: --drive (or the teacher alone, for perturbed
// expert data) mixed with --teacher at --beta. Throws ConfigError on bad names or weights.
std::unique_ptr<MixturePlanner> makeMixture(const DatasetArgs& args, const CameraRig& rig,
                                            uint64_t seed);
int cmdDatasetOne(const DatasetArgs& args);
int cmdDatasetInspect(const std::string& dir);
int cmdDatasetPreview(const std::string& dir, const std::string& out, int count);
// DAgger rounds (DaggerConfig in sim/loop/config.h) into out_dir: round-R/{data, train,
// invdriver.pt, closed-eval}, dagger.md, dagger.json and dagger.png; resumes per round.
// dist: one rank of a data-parallel run (train --dist's rendezvous): rank 0 collects, aggregates
// and scores, every rank fine-tunes; out_dir must be on a filesystem every rank reads.
int cmdDagger(const std::string& config, int rounds, const std::string& out_dir,
              const std::string& program, bool dist = false, const std::string& dist_store = "");
struct BenchArgs {
  std::string area;      // sim | render | planner | loop | train
  bool json = false;     // one JSON object of named figures instead of tables
  bool profile = false;  // planner: also the operator-by-operator profile and multiply-adds
  std::string weights;   // loop: InVDriver checkpoint (default: the shipped one)
  std::string data;      // train: a split with images (a camera dataset)
  int batch = 4;         // train: samples per step
  int threads = 2;       // planner, loop: torch threads
  std::vector<std::string> benchmark_args;  // passed to Google Benchmark
};
int cmdBench(const BenchArgs& args, const std::string& program);
// The collision and road-check benchmarks of `bench sim` (bench_collision.cpp).
void registerCollisionBenchmarks();

}  // namespace invd
