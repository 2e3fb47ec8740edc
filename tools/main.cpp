// invdrive: the command line of InvDrive (run suites, run one scenario, compare, bench).
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <climits>

#include "planner/baselines.h"
#include "planner/invdriver/fast/per_isa.h"
#include "tools/commands.h"
#include "tools/network_generator.h"
#include "tools/python_planner.h"
#include "tools/suite/stop_signals.h"

namespace {

std::string selfPath() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, size_t(n)) : "invdrive";
}

void addRunOptions(CLI::App* cmd, invd::RunArgs& a) {
  const auto names = invd::plannerNames();
  cmd->add_option("--planner", a.planner,
                  "sumo-expert, idm, constant-velocity, invdriver, ego-mlp or "
                  "python:MODULE:CALLABLE")
      ->check(CLI::Validator(
          [names](std::string& p) {
            if (invd::isPythonPlanner(p) || std::find(names.begin(), names.end(), p) != names.end())
              return std::string();
            return p + " is not a planner (" + CLI::detail::join(names) + ", python:M:F)";
          },
          "PLANNER"));
  cmd->add_option("--weights", a.weights, "checkpoint of a learned planner")
      ->check(CLI::ExistingFile);
  cmd->add_option("--threads", a.threads, "threads of a learned planner (default: cores / workers)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--seed", a.seed, "override every seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--loop-config", a.loop_config, "closed-loop settings YAML")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--log", a.log, "write logs/NAME__sSEED.jsonl, one line per tick");
  cmd->add_flag("--video", a.video, "write videos/NAME__sSEED.mp4 (cameras, BEV, HUD)");
  cmd->add_option("--video-every", a.video_every, "keep one tick in N in the video")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--width", a.width, "camera image width")->check(CLI::Range(16, 4096));
  cmd->add_option("--height", a.height, "camera image height")->check(CLI::Range(16, 4096));
}

}  // namespace

int main(int argc, char** argv) {
  // OpenMP threads that spin while waiting slow everything down when suite workers share the
  // two cores; a user's own setting wins.
  setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
  invd::kernelIsa();  // a bad INVD_ISA exits 2 here, before anything has run
  CLI::App app{"InvDrive: closed-loop driving simulation with SUMO traffic"};
  app.require_subcommand(1);
  invd::RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "run a scenario or a suite, one child process each");
  run_cmd->add_option("target", run.target, "scenario or suite YAML")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out, "output folder")->required();
  run_cmd->add_option("--workers", run.workers, "parallel scenarios")->check(CLI::Range(1, 64));
  run_cmd->add_flag("--resume", run.resume, "skip scenarios whose result is already written");
  run_cmd->add_option("--shard", run.shard, "I/N: run the I-th of N balanced slices (merge)");
  addRunOptions(run_cmd, run);

  invd::RunArgs one;
  auto* one_cmd = app.add_subcommand("run-one", "run one scenario in this process");
  one_cmd->add_option("scenario", one.target, "scenario YAML")
      ->required()
      ->check(CLI::ExistingFile);
  one_cmd->add_option("--out", one.out, "result JSON (default: print)");
  one_cmd->add_option("--loop-config-sha256", one.loop_config_sha256,
                      "refuse a --loop-config file whose SHA-256 differs (run's children)");
  addRunOptions(one_cmd, one);

  std::string check_target, check_loop, check_model;
  auto* check_cmd = app.add_subcommand(
      "check", "validate a scenario or suite (and configs) without running: exit 0 or 2");
  check_cmd->add_option("target", check_target, "scenario or suite YAML")->required();
  check_cmd->add_option("--loop-config", check_loop, "loop config YAML");
  check_cmd->add_option("--model-config", check_model, "InVDriver model config YAML");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  auto* merge_cmd =
      app.add_subcommand("merge", "merge the outputs of run/dataset --shard into one");
  merge_cmd->add_option("dirs", merge_dirs, "shard output folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge_cmd->add_option("--out", merge_out, "merged output folder")->required();

  std::string generate_spec, generate_out;
  auto* generate_cmd = app.add_subcommand(
      "generate", "scenarios on generated networks (netgenerate) from a spec file");
  generate_cmd->add_option("spec", generate_spec, "generator spec YAML (scenarios/generated/)")
      ->required()
      ->check(CLI::ExistingFile);
  generate_cmd->add_option("--out", generate_out, "folder for nets/, scenarios/ and suite.yaml")
      ->required();

  invd::CompareArgs cmp;
  auto* cmp_cmd = invd::addCompareCommand(app, cmp);

  std::string ablate_file, ablate_out;
  auto* ablate_cmd = app.add_subcommand(
      "ablate", "an ablation table: train every row and seed, open and closed loop (resumable)");
  ablate_cmd->add_option("ablation", ablate_file, "ablation YAML (planner/configs/table2/)")
      ->required()
      ->check(CLI::ExistingFile);
  ablate_cmd->add_option("--out", ablate_out, "output folder (resumed per row and seed)")
      ->required();
  bool ablate_dry = false;
  ablate_cmd->add_flag("--dry-run", ablate_dry, "check, list the steps done and to do; run none");

  std::vector<std::string> table_files;
  auto* table_cmd = app.add_subcommand("table", "Markdown table of suite aggregates");
  table_cmd->add_option("results", table_files, "results.json files")
      ->required()
      ->check(CLI::ExistingFile);

  invd::DatasetArgs ds;
  std::string inspect_dir, preview_dir;
  int preview_count = 6;
  auto* ds_cmd = app.add_subcommand("dataset", "expert rollouts to a training set (shards)");
  ds_cmd->add_option("suite", ds.target, "suite or scenario YAML")->check(CLI::ExistingFile);
  ds_cmd->add_option("--out", ds.out, "dataset folder (with --preview: PNG folder)");
  ds_cmd->add_option("--workers", ds.workers, "parallel rollouts")->check(CLI::Range(1, 64));
  ds_cmd->add_flag("--resume", ds.resume, "keep the shards already written");
  ds_cmd->add_option("--shard", ds.shard, "I/N: collect the I-th of N balanced slices (merge)");
  ds_cmd->add_option("--width", ds.width, "camera image width")->check(CLI::Range(16, 4096));
  ds_cmd->add_option("--height", ds.height, "camera image height")->check(CLI::Range(16, 4096));
  ds_cmd->add_option("--inspect", inspect_dir, "print counts of a dataset folder")
      ->check(CLI::ExistingDirectory);
  ds_cmd->add_option("--preview", preview_dir, "draw labels over images of a dataset folder")
      ->check(CLI::ExistingDirectory);
  ds_cmd->add_option("--count", preview_count, "samples to preview")->check(CLI::Range(1, 1000));
  auto on_policy = [](CLI::App* cmd, invd::DatasetArgs& d) {
    cmd->add_option("--drive", d.drive,
                    "on-policy data: the learner that drives (invdriver or "
                    "a baseline); default: sumo-expert rollouts");
    cmd->add_option("--weights", d.weights, "the learner's checkpoint (invdriver)");
    cmd->add_option("--teacher", d.teacher, "the privileged planner whose plan labels each state");
    cmd->add_option("--beta", d.beta, "probability that the teacher's plan is executed")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--perturb", d.perturb,
                    "probability per planning call that a perturbation "
                    "(lateral offset, heading error) starts")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--threads", d.threads, "torch threads of the learner")
        ->check(CLI::Range(1, 64));
    cmd->add_flag("--no-images", d.no_images,
                  "record no camera images (data for ground-truth perception or the ego-MLP)");
  };
  on_policy(ds_cmd, ds);
  invd::DatasetArgs ds_one;
  on_policy(app.add_subcommand("dataset-one", "record one rollout (a child)"), ds_one);
  auto* ds_one_cmd = app.get_subcommand("dataset-one");
  ds_one_cmd->add_option("scenario", ds_one.target, "scenario YAML")
      ->required()
      ->check(CLI::ExistingFile);
  ds_one_cmd->add_option("--out", ds_one.out, "result JSON in DIR/scenarios/")->required();
  ds_one_cmd->add_option("--seed", ds_one.seed, "seed")->check(CLI::NonNegativeNumber);
  ds_one_cmd->add_option("--width", ds_one.width, "camera image width")
      ->check(CLI::Range(16, 4096));
  ds_one_cmd->add_option("--height", ds_one.height, "camera image height")
      ->check(CLI::Range(16, 4096));

  std::string dagger_config, dagger_out;
  int dagger_rounds = 1;
  auto* dagger_cmd = app.add_subcommand("dagger",
                                        "on-policy rounds: collect with a teacher, "
                                        "aggregate, fine-tune, score");
  dagger_cmd->add_option("--config", dagger_config, "DAgger recipe YAML (planner/configs/)")
      ->required()
      ->check(CLI::ExistingFile);
  dagger_cmd->add_option("--rounds", dagger_rounds, "rounds to have done")
      ->check(CLI::Range(1, 100));
  dagger_cmd->add_option("--out", dagger_out, "output folder (resumed per round)")->required();
  bool dagger_dist = false;
  std::string dagger_store;
  dagger_cmd->add_flag("--dist", dagger_dist,
                       "data-parallel fine-tuning, one rank per process (as train --dist); rank 0 "
                       "alone collects and scores");
  dagger_cmd->add_option("--dist-store", dagger_store,
                         "with --dist: rendezvous through this file on a shared filesystem");

  std::string render_scenario, render_out;
  double render_at = 0;
  int render_seed = -1, render_w = invd::CameraRig::kDefaultWidth,
      render_h = invd::CameraRig::kDefaultHeight;
  auto* render_cmd = app.add_subcommand("render", "render one moment: six PNGs, BEV, rig.json");
  render_cmd->add_option("scenario", render_scenario, "scenario YAML")
      ->required()
      ->check(CLI::ExistingFile);
  render_cmd->add_option("--at", render_at, "scenario time, s")->required();
  render_cmd->add_option("--out", render_out, "output folder")->required();
  render_cmd->add_option("--seed", render_seed, "seed")->check(CLI::NonNegativeNumber);
  render_cmd->add_option("--width", render_w, "image width")->check(CLI::Range(16, 4096));
  render_cmd->add_option("--height", render_h, "image height")->check(CLI::Range(16, 4096));

  invd::TrainArgs tr;
  auto* train_cmd = app.add_subcommand("train", "train InVDriver (or the ego-MLP baseline)");
  train_cmd->add_option("--config", tr.config, "model config YAML (planner/configs/)")
      ->check(CLI::ExistingFile);
  train_cmd->add_option("--data", tr.data, "training split folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  train_cmd->add_option("--eval", tr.eval, "validation split folder")
      ->check(CLI::ExistingDirectory);
  train_cmd->add_option("--out", tr.out, "checkpoint path")->required();
  train_cmd->add_flag("--resume", tr.resume, "continue where the last run stopped");
  train_cmd->add_option("--init", tr.init, "start from this checkpoint's weights (fine-tune)")
      ->check(CLI::ExistingFile);
  train_cmd
      ->add_option("--init-parts", tr.init_parts,
                   "start from the tensors of these checkpoints that fit by name and shape, "
                   "later over earlier (comma-separated)")
      ->delimiter(',')
      ->check(CLI::ExistingFile)
      ->excludes("--init");
  train_cmd
      ->add_option("--prior-from", tr.prior_from,
                   "ego-MLP checkpoint: the plan prior of a plan_prior model")
      ->check(CLI::ExistingFile);
  train_cmd->add_flag("--ego-mlp", tr.ego_mlp, "train the ego-status-only MLP baseline");
  train_cmd->add_option("--threads", tr.threads, "torch threads")->check(CLI::Range(1, 64));
  train_cmd->add_option("--seed", tr.seed, "seed")->check(CLI::NonNegativeNumber);
  train_cmd->add_option("--batch", tr.batch, "batch size")->check(CLI::Range(1, 256));
  train_cmd->add_option("--steps", tr.steps, "optimizer steps")->check(CLI::Range(1, 10000000));
  train_cmd->add_option("--warmup", tr.warmup, "warm-up steps")->check(CLI::NonNegativeNumber);
  train_cmd
      ->add_option("--stage1-steps", tr.stage1_steps,
                   "steps with planning losses off (VAD's first stage)")
      ->check(CLI::NonNegativeNumber);
  train_cmd
      ->add_option("--oversample-turns", tr.oversample_turns,
                   "copies per epoch of left/right samples")
      ->check(CLI::Range(1, 100));
  train_cmd
      ->add_option("--oversample-braking", tr.oversample_braking,
                   "copies per epoch of samples whose label slows by >= 3 m/s")
      ->check(CLI::Range(1, 100));
  train_cmd
      ->add_option("--oversample-stopping", tr.oversample_stopping,
                   "copies per epoch of samples whose label ends standing while the ego moves")
      ->check(CLI::Range(1, 100));
  train_cmd->add_option("--lr", tr.lr, "peak learning rate")->check(CLI::PositiveNumber);
  train_cmd->add_option("--eval-every", tr.eval_every, "validation every N steps");
  train_cmd->add_option("--time-budget", tr.time_budget, "minutes; stop cleanly when reached")
      ->check(CLI::NonNegativeNumber);
  train_cmd->add_option("--checkpoint-minutes", tr.checkpoint_minutes, "checkpoint period")
      ->check(CLI::PositiveNumber);
  train_cmd->add_flag("--dist", tr.dist,
                      "one rank of a data-parallel run: RANK, WORLD_SIZE, MASTER_ADDR, "
                      "MASTER_PORT (torchrun) or SLURM_PROCID, SLURM_NTASKS (srun); --batch "
                      "is per rank");
  train_cmd->add_option("--dist-store", tr.dist_store,
                        "with --dist: rendezvous through this file on a shared filesystem");

  train_cmd
      ->add_option("--bev-cache", tr.bev_cache,
                   "read the BEV features of --data from this cache (cache-features)")
      ->check(CLI::ExistingFile);

  invd::CacheFeaturesArgs cf;
  auto* cf_cmd = app.add_subcommand("cache-features",
                                    "cache a camera checkpoint's BEV features of a split (fp16)");
  cf_cmd->add_option("--weights", cf.weights, "InVDriver camera checkpoint (the trunk)")
      ->required()
      ->check(CLI::ExistingFile);
  cf_cmd->add_option("--data", cf.data, "split folder")->required()->check(CLI::ExistingDirectory);
  cf_cmd->add_option("--out", cf.out, "cache file")->required();
  cf_cmd->add_option("--threads", cf.threads, "torch threads")->check(CLI::Range(1, 64));
  cf_cmd->add_option("--batch", cf.batch, "samples per forward pass")->check(CLI::Range(1, 256));

  invd::CheckpointConfigArgs cc;
  auto* cc_cmd = app.add_subcommand("checkpoint-config",
                                    "show a checkpoint's config, or write it again with overrides");
  cc_cmd->add_option("--weights", cc.weights, "InVDriver checkpoint")
      ->required()
      ->check(CLI::ExistingFile);
  cc_cmd->add_option("--set", cc.set, "KEY=VALUE (JSON value; nested as loss.depth), repeatable");
  cc_cmd->add_option("--out", cc.out, "checkpoint to write (may be --weights)");

  invd::EvalArgs ev;
  auto* eval_cmd = app.add_subcommand("eval", "open-loop evaluation on a dataset split");
  eval_cmd->add_option("--weights", ev.weights, "InVDriver checkpoint")->check(CLI::ExistingFile);
  eval_cmd->add_option("--ego-mlp-weights", ev.ego_mlp_weights, "ego-MLP checkpoint")
      ->check(CLI::ExistingFile);
  eval_cmd->add_option("--data", ev.data, "split folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  eval_cmd->add_option("--out", ev.out, "output folder")->required();
  eval_cmd->add_option("--threads", ev.threads, "torch threads")->check(CLI::Range(1, 64));
  eval_cmd->add_option("--max-samples", ev.max_samples, "evaluate this many samples");

  invd::BenchArgs bench;
  auto* bench_cmd = app.add_subcommand("bench", "benchmarks (Google Benchmark)");
  bench_cmd->add_option("area", bench.area, "sim, render, planner, loop or train")
      ->required()
      ->check(CLI::IsMember({"sim", "render", "planner", "loop", "train"}));
  bench_cmd->add_option("--data", bench.data, "train: a split recorded with images")
      ->check(CLI::ExistingDirectory);
  bench_cmd->add_option("--batch", bench.batch, "train: samples per step")
      ->check(CLI::Range(1, 256));
  bench_cmd->add_flag("--json", bench.json, "print one JSON object of named figures");
  bench_cmd->add_flag("--profile", bench.profile,
                      "planner: also where a call's time goes, operator by operator, and its "
                      "multiply-adds; train: the same for a step of the heads on cached "
                      "features");
  bench_cmd
      ->add_option("--weights", bench.weights,
                   "loop: InVDriver checkpoint; planner --profile: profile this "
                   "checkpoint's model instead of the cpu profile")
      ->check(CLI::ExistingFile);
  bench_cmd->add_option("--threads", bench.threads, "planner, loop: torch threads")
      ->check(CLI::Range(1, 64));
  bench_cmd->add_option("--benchmark-args", bench.benchmark_args, "passed to Google Benchmark");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  // The long commands take SIGINT and SIGTERM themselves (tools/suite/stop_signals.h): they stop
  // their children, keep what finished, and exit 130 / 143. Blocked before any thread starts.
  const bool dataset_run = *ds_cmd && inspect_dir.empty() && preview_dir.empty();
  if (*run_cmd || dataset_run || *train_cmd || *dagger_cmd || *ablate_cmd || *cf_cmd)
    invd::blockStopSignals();
  try {
    if (*run_cmd) return invd::cmdRun(run, selfPath());
    if (*one_cmd) return invd::cmdRunOne(one);
    if (*check_cmd) return invd::cmdCheck(check_target, check_loop, check_model);
    if (*ds_cmd) {
      if (!inspect_dir.empty()) return invd::cmdDatasetInspect(inspect_dir);
      if (!preview_dir.empty()) {
        if (ds.out.empty()) throw CLI::RequiredError("--out");
        return invd::cmdDatasetPreview(preview_dir, ds.out, preview_count);
      }
      if (ds.target.empty() || ds.out.empty())
        throw CLI::RequiredError("SUITE and --out (or --inspect / --preview)");
      return invd::cmdDataset(ds, selfPath());
    }
    if (*ds_one_cmd) return invd::cmdDatasetOne(ds_one);
    if (*render_cmd)
      return invd::cmdRender(render_scenario, render_at, render_seed, render_w, render_h,
                             render_out);
    if (*train_cmd) return invd::cmdTrain(tr);
    if (*dagger_cmd)
      return invd::cmdDagger(dagger_config, dagger_rounds, dagger_out, selfPath(), dagger_dist,
                             dagger_store);
    if (*eval_cmd) return invd::cmdEval(ev);
    if (*cc_cmd) return invd::cmdCheckpointConfig(cc);
    if (*cf_cmd) return invd::cmdCacheFeatures(cf);
    if (*table_cmd) return invd::cmdTable(table_files);
    if (*cmp_cmd) return invd::cmdCompare(cmp, selfPath());
    if (*ablate_cmd) return invd::cmdAblate(ablate_file, ablate_out, selfPath(), ablate_dry);
    if (*merge_cmd) return invd::cmdMerge(merge_dirs, merge_out);
    if (*generate_cmd) return invd::cmdGenerate(generate_spec, generate_out);
    if (*bench_cmd) return invd::cmdBench(bench, selfPath());
  } catch (const CLI::Error& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
