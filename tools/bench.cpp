// invdrive bench: Google Benchmark cases, reported as Google Benchmark tables or one JSON object
// of named figures. Area sim: closed-loop simulation speed without rendering or learned planner;
// loop: with both (tools/bench_loop.h).
#include "planner/invdriver/bench.h"

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "planner/baselines.h"
#include "planner/dataset.h"
#include "planner/invdriver/fast/per_isa.h"
#include "planner/invdriver/profile.h"
#include "planner/invdriver/runtime.h"
#include "planner/invdriver/train/train_bench.h"
#include "render/memory.h"
#include "render/scene_renderer.h"
#include "sim/loop/scenario_runner.h"
#include "tools/bench_loop.h"
#include "tools/commands.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

// Collects every run's counters so --json can print named figures.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  explicit CollectingReporter(bool quiet) : quiet_(quiet) {}
  bool ReportContext(const Context& c) override {
    return quiet_ ? true : benchmark::ConsoleReporter::ReportContext(c);
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      for (const auto& [k, v] : r.counters) figures[r.benchmark_name() + "/" + k] = v.value;
    if (!quiet_) benchmark::ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> figures;

 private:
  bool quiet_;
};

std::string sourceDir() {
  for (fs::path p = fs::current_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
    if (fs::exists(p / "scenarios/suites/default.yaml")) return p.string();
  return ".";
}

void registerSim(const std::string& program) {
  const std::string root = sourceDir();
  const std::string suite = root + "/scenarios/suites/default.yaml";
  auto jobs = std::make_shared<std::vector<SuiteJob>>(planJobs(suite, 0, nullptr));
  // One worker, in process: simulated seconds per wall second over the default suite.
  benchmark::RegisterBenchmark(
      "sim/idm_default_suite",
      [jobs](benchmark::State& st) {
        double sim_s = 0, wall_s = 0;
        for (auto _ : st) {
          for (const auto& job : *jobs) {
            ScenarioSpec spec = loadScenario(job.scenario_file);
            const RoadNetwork net = RoadNetwork::load(spec.map_path);
            resolveAndCheck(spec, net);
            const ExtractedMap map = extractMap(net);
            const LoopConfig loop;
            IdmPlanner planner;
            const auto t0 = std::chrono::steady_clock::now();
            const RunRecord rec = runClosedLoop({spec, net, map, job.seed, loop, false}, planner);
            wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            sim_s += rec.ticks.size() * rec.dt;
          }
        }
        st.counters["sim_realtime_factor"] = sim_s / std::max(wall_s, 1e-9);
        st.counters["sim_seconds"] = sim_s;
      })
      ->Iterations(1)
      ->Unit(benchmark::kSecond);
  // The suite through child processes with one and with two workers.
  for (int workers : {1, 2}) {
    benchmark::RegisterBenchmark(
        ("sim/suite_workers_" + std::to_string(workers)).c_str(),
        [jobs, program, workers](benchmark::State& st) {
          for (auto _ : st) {
            SuiteRunOptions o;
            o.program = program;
            o.child_args = {"--planner", "idm"};
            o.out_dir = (fs::temp_directory_path() /
                         ("invd_bench_" + std::to_string(getpid()) + "_" + std::to_string(workers)))
                            .string();
            o.workers = workers;
            o.quiet = true;
            const auto t0 = std::chrono::steady_clock::now();
            runSuiteJobs(*jobs, o);
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            st.SetIterationTime(wall);
            st.counters["wall_s"] = wall;
            fs::remove_all(o.out_dir);
          }
        })
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kSecond);
  }
}

// Scenes of the default scenarios (every 0.5 s of a sumo-expert rollout) with their maps.
struct SceneSet {
  std::vector<std::unique_ptr<ExtractedMap>> maps;
  std::vector<std::pair<size_t, Scene>> scenes;  // map index, scene
};

std::shared_ptr<SceneSet> collectScenes(size_t max_scenarios) {
  auto set = std::make_shared<SceneSet>();
  const std::string suite = sourceDir() + "/scenarios/suites/default.yaml";
  const auto jobs = planJobs(suite, 0, nullptr);
  for (size_t i = 0; i < jobs.size() && i < max_scenarios; ++i) {
    ScenarioSpec spec = loadScenario(jobs[i].scenario_file);
    const RoadNetwork net = RoadNetwork::load(spec.map_path);
    resolveAndCheck(spec, net);
    set->maps.push_back(std::make_unique<ExtractedMap>(extractMap(net)));
    const LoopConfig loop;
    SumoExpertPlanner expert;
    const size_t m = set->maps.size() - 1;
    runClosedLoop({spec, net, *set->maps[m], 0, loop, true}, expert, [&](const TickView& v) {
      if (std::lround(v.scene.time * 10) % 5 != 0) return;
      set->scenes.push_back({m, v.scene});
      set->scenes.back().second.route = nullptr;  // owned by the finished simulation
    });
  }
  return set;
}

void registerRender() {
  auto set = collectScenes(12);
  for (auto [w, h] : std::vector<std::pair<int, int>>{{176, 99}, {640, 360}}) {
    benchmark::RegisterBenchmark(
        ("render/six_views_" + std::to_string(w) + "x" + std::to_string(h)).c_str(),
        [set, w, h](benchmark::State& st) {
          RenderConfig rc;
          rc.width = w;
          rc.height = h;
          SceneRenderer renderer(rc);
          const CameraRig rig = rc.rig();
          std::vector<CameraImage> images;
          size_t frames = 0, current_map = size_t(-1);
          double seconds = 0;
          for (auto _ : st) {
            for (const auto& [m, scene] : set->scenes) {
              if (m != current_map) {  // once per scenario, as in the loop
                renderer.setStaticMap(set->maps[m]->elements, set->maps[m]->drivable);
                current_map = m;
              }
              const auto t0 = std::chrono::steady_clock::now();
              renderer.render(scene, rig, &images);
              seconds +=
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
              ++frames;
            }
          }
          st.counters["render_fps"] = frames / std::max(seconds, 1e-9);
          st.counters["frame_ms"] = 1000.0 * seconds / std::max<size_t>(frames, 1);
          st.counters["rss_mb"] = double(renderMemory()) / (1024.0 * 1024.0);
        })
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
}

// A planner case that runs once: `measure` gives the figures, which become its counters.
void registerPlannerCase(const char* name,
                         std::function<std::vector<std::pair<const char*, double>>()> measure) {
  benchmark::RegisterBenchmark(name,
                               [measure](benchmark::State& st) {
                                 for (auto _ : st)
                                   for (const auto& [key, value] : measure())
                                     st.counters[key] = value;
                               })
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
}

void registerPlanner(const InvDriverConfig& config, const InvDriverConfig& gt_config, int threads) {
  registerPlannerCase("planner/ground_truth_planning", [gt_config, threads] {
    const GroundTruthPlanningBenchResult r = benchGroundTruthPlanning(gt_config, threads, 50, 3);
    return std::vector<std::pair<const char*, double>>{{"gt_planner_ms_mean", r.ms_mean},
                                                       {"gt_planner_ms_p95", r.ms_p95},
                                                       {"gt_parameters", double(r.parameters)}};
  });
  registerPlannerCase("planner/intra_attention_100x20", [threads] {
    const AttentionBenchResult r = benchIntraAttention(100, 20, 64, 4, threads, 20);
    return std::vector<std::pair<const char*, double>>{{"grouped_ms", r.grouped_ms},
                                                       {"dense_masked_ms", r.dense_masked_ms},
                                                       {"full_ms", r.full_ms},
                                                       {"attention_speedup", r.speedup},
                                                       {"max_abs_diff", r.max_abs_diff}};
  });
  registerPlannerCase("planner/full_attention_training_100x20", [threads] {
    const AttentionTrainingBenchResult r = benchFullAttentionTraining(100, 20, 16, threads, 6);
    return std::vector<std::pair<const char*, double>>{{"own_ms", r.own_ms},
                                                       {"torch_ms", r.torch_ms},
                                                       {"training_speedup", r.speedup},
                                                       {"max_grad_diff", r.max_grad_diff}};
  });
  registerPlannerCase("planner/inference_cpu_profile", [config, threads] {
    const InferenceBenchResult r = benchInference(config, threads, 30, 3);
    return std::vector<std::pair<const char*, double>>{
        {"planner_ms_mean", r.planner_ms_mean},
        {"planner_ms_p95", r.planner_ms_p95},
        {"model_ms_mean", r.model_ms_mean},
        {"reference_ms_mean", r.reference_ms_mean},
        {"reference_ms_p95", r.reference_ms_p95},
        {"plan_max_abs_diff", r.plan_max_abs_diff},
        {"parameters", double(r.parameters)},
        {"rss_mb", double(renderMemory()) / (1024.0 * 1024.0)}};
  });
  registerPlannerCase("planner/blas_kernels", [config, threads] {
    const BlasCoreBenchResult r = benchBlasCores(config, threads, 20, 2);
    return std::vector<std::pair<const char*, double>>{
        {"blas_ab", r.available ? 1.0 : 0.0},    {"blas_own_ms_mean", r.core_ms_mean},
        {"blas_own_ms_p95", r.core_ms_p95},      {"blas_avx512_ms_mean", r.avx512_ms_mean},
        {"blas_avx512_ms_p95", r.avx512_ms_p95}, {"blas_plan_max_abs_diff", r.plan_max_abs_diff}};
  });
  registerPlannerCase("planner/masked_vs_unmasked_call", [config, threads] {
    const AttentionModeCallResult r = benchAttentionModes(config, threads, 10, 2);
    return std::vector<std::pair<const char*, double>>{{"masked_call_ms", r.masked_ms_mean},
                                                       {"masked_call_ms_p95", r.masked_ms_p95},
                                                       {"unmasked_call_ms", r.unmasked_ms_mean},
                                                       {"unmasked_call_ms_p95", r.unmasked_ms_p95},
                                                       {"call_speedup", r.speedup}};
  });
}

// Training throughput on a real split: the trunk, the camera model's heads on cached BEV
// features, and the whole camera model, one after the other in one run.
void registerTrain(const std::string& data, int batch, int threads) {
  const InvDriverConfig trunk = loadInvDriverConfig(sourceDir() + "/planner/configs/trunk.yaml");
  const InvDriverConfig camera = loadInvDriverConfig(sourceDir() + "/planner/configs/camera.yaml");
  auto add = [&](const char* name, const InvDriverConfig& config, bool cached_bev) {
    registerPlannerCase(name, [config, data, batch, threads, cached_bev] {
      const TrainBenchResult r =
          benchTrainingSteps(config, data, cached_bev, batch, threads, 10, 2);
      return std::vector<std::pair<const char*, double>>{
          {"samples_per_s", r.samples_per_s}, {"step_ms_mean", r.step_ms_mean},
          {"step_ms_p95", r.step_ms_p95},     {"batch_ms", r.batch_ms},
          {"forward_ms", r.forward_ms},       {"loss_ms", r.loss_ms},
          {"backward_ms", r.backward_ms},     {"optimizer_ms", r.optimizer_ms}};
    });
  };
  add("train/trunk", trunk, false);
  add("train/heads_on_cached_bev", camera, true);
  add("train/camera_model", camera, false);
}

void registerLoop(const LoopBenchOptions& options,
                  std::shared_ptr<std::vector<LoopBenchCase>> result) {
  benchmark::RegisterBenchmark(
      "loop/invdriver_six_cameras",
      [options, result](benchmark::State& st) {
        for (auto _ : st) *result = benchLoop(options);
        for (const auto& c : *result)
          st.counters[c.replan_period > 0.15 ? "rtf_replan_0.5s" : "rtf_every_tick"] =
              c.realtimeFactor();
      })
      ->Iterations(1)
      ->Unit(benchmark::kSecond);
}

}  // namespace

int cmdBench(const BenchArgs& a, const std::string& program) {
  const std::string& area = a.area;
  const bool json = a.json;
  std::vector<std::string> args{"invdrive-bench"};
  args.insert(args.end(), a.benchmark_args.begin(), a.benchmark_args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  int argc = int(argv.size());
  benchmark::Initialize(&argc, argv.data());
  if (area == "sim") {
    registerSim(program);
    registerCollisionBenchmarks();
  }
  if (area == "render") registerRender();
  if (area == "train") {
    if (a.data.empty() || listShards(a.data).empty()) {
      std::fprintf(stderr, "bench train: --data must name a split recorded with images\n");
      return 2;
    }
    registerTrain(a.data, a.batch, a.threads);
  }
  InvDriverConfig cpu;
  if (area == "planner") {
    cpu = loadInvDriverConfig(sourceDir() + "/planner/configs/cpu.yaml");
    registerPlanner(cpu,
                    loadInvDriverConfig(sourceDir() + "/planner/configs/cpu-gt-route-frame.yaml"),
                    a.threads);
  }
  LoopBenchOptions loop;
  loop.root = sourceDir();
  loop.weights = a.weights;
  loop.threads = a.threads;
  auto loop_result = std::make_shared<std::vector<LoopBenchCase>>();
  if (area == "loop") registerLoop(loop, loop_result);
  CollectingReporter reporter(json);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  InferenceProfile profile;
  if (area == "planner" && a.profile) {
    // --weights: that checkpoint's model (e.g. the shipped camera InVDriver), not the cpu profile.
    profile = profileInference(cpu, a.threads, 5, 3, false, a.weights);
    const std::string profiled =
        a.weights.empty() ? "planner/configs/cpu.yaml, random weights" : a.weights;
    if (!json)
      std::printf("\nProfiled: %s.\n%s\nKernels: %s (INVD_ISA), BLAS core %s.\n", profiled.c_str(),
                  profileMarkdown(profile).c_str(), kernelIsa(), blasCore().c_str());
  }
  if (area == "loop" && !json) std::printf("\n%s", loopBenchMarkdown(*loop_result).c_str());
  if (area == "train" && a.profile && !json) {
    const InvDriverConfig camera =
        loadInvDriverConfig(sourceDir() + "/planner/configs/camera.yaml");
    std::printf(
        "\nOne training step of the camera model's heads on cached BEV features "
        "(batch %d):\n\n%s",
        a.batch,
        profileMarkdown(profileTrainingSteps(camera, a.data, true, a.batch, a.threads)).c_str());
  }
  if (json) {
    nlohmann::json out;
    if (area == "loop") {
      std::printf("%s\n", toJson(*loop_result, loop).dump(2).c_str());
      return 0;
    }
    const auto& f = reporter.figures;
    // Google Benchmark appends "/iterations:1" etc. to names: match "<name>/.../<counter>".
    auto get = [&f](const std::string& k) {
      const std::string name = k.substr(0, k.find('/', k.find('/') + 1));
      const std::string counter = k.substr(k.rfind('/'));
      for (const auto& [key, v] : f)
        if (key.rfind(name + "/", 0) == 0 && key.size() >= counter.size() &&
            key.compare(key.size() - counter.size(), counter.size(), counter) == 0)
          return v;
      return -1.0;
    };
    if (area == "planner") {
      for (const char* k :
           {"grouped_ms", "dense_masked_ms", "full_ms", "attention_speedup", "max_abs_diff"})
        out[k] = get(std::string("planner/intra_attention_100x20/") + k);
      for (const char* k : {"own_ms", "torch_ms", "training_speedup", "max_grad_diff"})
        out[std::string("full_training_") + k] =
            get(std::string("planner/full_attention_training_100x20/") + k);
      for (const char* k : {"planner_ms_mean", "planner_ms_p95", "model_ms_mean", "parameters",
                            "rss_mb", "reference_ms_mean", "reference_ms_p95", "plan_max_abs_diff"})
        out[k] = get(std::string("planner/inference_cpu_profile/") + k);
      for (const char* k : {"gt_planner_ms_mean", "gt_planner_ms_p95", "gt_parameters"})
        out[k] = get(std::string("planner/ground_truth_planning/") + k);
      for (const char* k : {"masked_call_ms", "masked_call_ms_p95", "unmasked_call_ms",
                            "unmasked_call_ms_p95", "call_speedup"})
        out[k] = get(std::string("planner/masked_vs_unmasked_call/") + k);
      for (const char* k : {"blas_ab", "blas_own_ms_mean", "blas_own_ms_p95", "blas_avx512_ms_mean",
                            "blas_avx512_ms_p95", "blas_plan_max_abs_diff"})
        out[k] = get(std::string("planner/blas_kernels/") + k);
      out["blas_core"] = blasCore();
      out["blas_avx512_core"] = avx512BlasCore();
      out["kernel_isa"] = kernelIsa();  // the planner's own kernels (INVD_ISA forces one)
      out["speedup_vs_reference"] = out["reference_ms_mean"].get<double>() /
                                    std::max(out["planner_ms_mean"].get<double>(), 1e-9);
      if (a.profile) {
        out["profiled_weights"] = a.weights;  // empty: cpu.yaml with random weights
        out["macs_per_call"] = profile.macs;
        out["profiled_call_ms"] = profile.call_ms;
        out["profiled_gflops"] = profile.gflops();
        out["sgemm_gflops"] = profile.ceiling.sgemm_gflops;
        out["path_sgemm_gflops"] = profile.ceiling.path_sgemm_gflops;
        out["path_blas_core"] = profile.ceiling.path_blas_core;
        out["ceiling_share"] = profile.gflops() / std::max(profile.ceiling.path_sgemm_gflops, 1e-9);
        out["nominal_peak_gflops"] = profile.ceiling.nominal_gflops;
        for (size_t i = 0; i < profile.ops.size() && i < 10; ++i)
          out["top_ops_self_ms"][profile.ops[i].op] = profile.ops[i].self_ms;
      }
      std::printf("%s\n", out.dump(2).c_str());
      return 0;
    }
    if (area == "train") {
      for (const char* c : {"trunk", "heads_on_cached_bev", "camera_model"})
        for (const char* k : {"samples_per_s", "step_ms_mean", "step_ms_p95", "batch_ms",
                              "forward_ms", "loss_ms", "backward_ms", "optimizer_ms"})
          out[std::string(c) + "_" + k] = get(std::string("train/") + c + "/" + k);
      out["kernel_isa"] = kernelIsa();
      out["blas_core"] = blasCore();
      std::printf("%s\n", out.dump(2).c_str());
      return 0;
    }
    if (area == "render") {
      out["render_fps"] = get("render/six_views_176x99/render_fps");
      out["render_frame_ms"] = get("render/six_views_176x99/frame_ms");
      out["render_fps_640x360"] = get("render/six_views_640x360/render_fps");
      out["render_rss_mb"] = get("render/six_views_640x360/rss_mb");
      std::printf("%s\n", out.dump(2).c_str());
      return 0;
    }
    out["drivable_area_us_per_box"] = get("sim/drivable_area_3600_lanes/us_per_box");
    out["infraction_check_us_per_tick"] = get("sim/infraction_check_100_agents/us_per_tick");
    out["sim_realtime_factor"] = get("sim/idm_default_suite/sim_realtime_factor");
    out["sim_seconds"] = get("sim/idm_default_suite/sim_seconds");
    const double w1 = get("sim/suite_workers_1/wall_s");
    const double w2 = get("sim/suite_workers_2/wall_s");
    out["suite_wall_s_1_worker"] = w1;
    out["suite_wall_s_2_workers"] = w2;
    out["suite_speedup_2_workers"] = w2 > 0 ? w1 / w2 : -1.0;
    std::printf("%s\n", out.dump(2).c_str());
  }
  return 0;
}

}  // namespace invd
