#include "tools/commands.h"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "planner/baselines.h"
#include "sim/loop/video_observer.h"
#include "sim/traffic/map_extraction.h"
#include "sim/traffic/route_path.h"
#include "sim/world/atomic_file.h"
#include "tools/python_planner.h"
#include "tools/report/html_report.h"
#include "tools/report/results.h"
#include "tools/report/run_trace.h"
#include "tools/suite/provenance.h"
#include "tools/suite/run_one.h"
#include "tools/suite/shards.h"

namespace invd {
namespace fs = std::filesystem;

LoopConfig loopConfigFrom(const std::string& path) {
  return path.empty() ? LoopConfig{} : loadLoopConfig(path);
}

std::vector<SuiteJob> selectShard(const std::vector<SuiteJob>& jobs, const std::string& spec,
                                  const std::string& suite, const nlohmann::json& provenance,
                                  const std::string& out) {
  if (spec.empty()) return jobs;
  const ShardSpec s = parseShard(spec);
  std::vector<SuiteJob> mine;
  double expected = 0, total = 0;
  for (const auto& j : jobs) total += j.duration;
  for (size_t i : shardJobs(jobs, s)) {
    mine.push_back(jobs[i]);
    expected += jobs[i].duration;
  }
  writeFileAtomically(out + "/shard.json",
                      shardManifest(suite, s, jobs, provenance).dump(2) + "\n");
  spdlog::info("shard {}: {} of {} runs, {:.0f} of {:.0f} simulated s", spec, mine.size(),
               jobs.size(), expected, total);
  return mine;
}

namespace {

// The files report.html shows of each run (traces, thumbnails, videos), from shard folders;
// videos are hard-linked where the file system allows it.
void copyReportFiles(const std::vector<std::string>& dirs, const std::string& out) {
  for (const char* sub : {"traces", "report_files", "videos"})
    for (const auto& dir : dirs) {
      if (!fs::is_directory(dir + "/" + sub)) continue;
      fs::create_directories(out + "/" + sub);
      for (const auto& f : fs::directory_iterator(dir + "/" + sub)) {
        const fs::path to = fs::path(out) / sub / f.path().filename();
        std::error_code ec;
        fs::remove(to, ec);
        if (std::string(sub) == "videos") fs::create_hard_link(f.path(), to, ec);
        if (std::string(sub) != "videos" || ec) fs::copy_file(f.path(), to);
      }
    }
}

}  // namespace

void logRunPage(const std::string& dir) {
  try {
    spdlog::info("page: {}", writeRunPage(dir));
  } catch (const std::exception& e) {
    spdlog::error("report.html: {}", e.what());
  }
}

int cmdMerge(const std::vector<std::string>& dirs, const std::string& out) {
  try {
    const bool dataset = fs::exists(dirs.front() + "/index.json");
    const MergedShards m = mergeShards(dirs, dataset ? "index.json" : "results.json",
                                       dataset ? "rollouts" : "scenarios");
    const std::string files = dataset ? "shards" : "scenarios";
    fs::create_directories(out + "/" + files);
    for (const auto& dir : dirs)  // the per-run files, so that --resume and training find them
      for (const auto& f : fs::directory_iterator(dir + "/" + files))
        fs::copy_file(f.path(), fs::path(out) / files / f.path().filename(),
                      fs::copy_options::overwrite_existing);
    if (!dataset) copyReportFiles(dirs, out);
    if (dataset) {
      nlohmann::json index = m.first;
      long samples = 0;
      for (const auto& r : m.runs) samples += r.value("samples", 0);
      index["rollouts"] = m.runs;
      index["samples"] = samples;
      writeFileAtomically(out + "/index.json", index.dump(2) + "\n");
    } else {
      const auto w = m.first.value("weights", nlohmann::json());
      writeSuiteOutputs(
          {m.first.value("suite", std::string()), m.first.value("planner", std::string()),
           w.is_string() ? w.get<std::string>() : std::string(), m.runs},
          out);
      logRunPage(out);
    }
    spdlog::info("merge: {} runs from {} shard folders -> {}", m.runs.size(), dirs.size(), out);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

int cmdCheck(const std::string& target, const std::string& loop_config,
             const std::string& model_config) {
  try {
    if (!fs::is_regular_file(target)) throw ConfigError(target + ": no such file");
    loopConfigFrom(loop_config);
    if (!model_config.empty()) loadInvDriverConfig(model_config);
    std::string suite;
    const auto jobs = planJobs(target, -1, &suite);
    std::printf("ok: %s, %zu runs\n", suite.c_str(), jobs.size());
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

int cmdRun(const RunArgs& a, const std::string& program) {
  std::string suite;
  std::vector<SuiteJob> jobs;
  nlohmann::json provenance;  // of the run (provenance.h), computed once
  LoopConfig loop;
  std::string loop_file, loop_yaml;
  try {
    if ((a.planner == "invdriver" || a.planner == "ego-mlp") && a.weights.empty())
      throw ConfigError("--planner " + a.planner + " needs --weights CHECKPOINT");
    const bool python = isPythonPlanner(a.planner);
    if (!a.weights.empty() && a.planner != "invdriver" && a.planner != "ego-mlp" && !python)
      throw ConfigError("--planner " + a.planner + " takes no --weights");
    if (!a.weights.empty() && !fs::exists(a.weights))
      throw ConfigError(a.weights + ": no such checkpoint");
    // Built once here (a Python module imported, a checkpoint loaded), so that a bad module or
    // checkpoint is refused before the suite starts.
    if (python)
      makePlanner(a.planner, a.weights, CameraRig::nuscenes(a.width, a.height), 1);
    else if (!a.weights.empty())
      checkWeights(a.planner, a.weights, CameraRig::nuscenes(a.width, a.height));
    loop = loopConfigFrom(a.loop_config);
    jobs = planJobs(a.target, a.seed, &suite);
    fs::create_directories(a.out);
    // Parsed once, here: the children read these settings back from a file whose hash they check.
    loop_file = (fs::path(a.out) / "loop_config.resolved.yaml").string();
    loop_yaml = toYaml(loop);
    writeFileAtomically(loop_file, loop_yaml);
    provenance = runProvenance(a.planner, a.weights, a.loop_config);
    jobs = selectShard(jobs, a.shard, suite, provenance, a.out);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  SuiteRunOptions o;
  o.program = program;
  o.out_dir = a.out;
  o.workers = a.workers;
  o.resume = a.resume;
  o.timeout_factor = loop.timeout_factor;
  o.min_timeout = loop.min_timeout;
  o.provenance = jobStamp(provenance);
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = a.threads > 0 ? a.threads : std::max(1, cores / std::max(1, a.workers));
  o.child_args = {"--planner", a.planner, "--threads", std::to_string(threads)};
  if (!a.weights.empty()) o.child_args.insert(o.child_args.end(), {"--weights", a.weights});
  o.child_args.insert(o.child_args.end(),
                      {"--loop-config", loop_file, "--loop-config-sha256", sha256(loop_yaml)});
  if (a.log) o.child_args.push_back("--log");
  if (a.video)
    o.child_args.insert(o.child_args.end(),
                        {"--video", "--video-every", std::to_string(a.video_every), "--width",
                         std::to_string(a.width), "--height", std::to_string(a.height)});
  spdlog::info("{}: {} runs with {} on {} worker(s) -> {}", suite, jobs.size(), a.planner,
               a.workers, a.out);
  if ((a.planner == "invdriver" || isPythonPlanner(a.planner)) && !a.video)
    o.child_args.insert(o.child_args.end(),
                        {"--width", std::to_string(a.width), "--height", std::to_string(a.height)});
  SuiteReport report{suite, a.planner, a.weights, runSuiteJobs(jobs, o)};
  writeSuiteOutputs(report, a.out);
  size_t errors = 0, interrupted = 0;
  for (const auto& r : report.scenarios) {
    interrupted += isInterrupted(r);
    errors += !isInterrupted(r) && r["status"] != "ok";
  }
  spdlog::info("report: {}/report.md ({} ok, {} failed{})", a.out,
               jobs.size() - errors - interrupted, errors,
               interrupted ? ", " + std::to_string(interrupted) + " interrupted" : "");
  logRunPage(a.out);
  return suiteExitCode(report.scenarios);
}

int cmdRunOne(const RunArgs& a) {
  ScenarioSpec spec;
  std::unique_ptr<RoadNetwork> net;
  std::unique_ptr<Planner> planner;
  RunOneOptions o;
  try {
    o.rig = CameraRig::nuscenes(a.width, a.height);  // one rig: the planner's and the renderer's
    planner = makePlanner(a.planner, a.weights, o.rig, a.threads > 0 ? a.threads : 2);
    if (!a.loop_config_sha256.empty() && sha256File(a.loop_config) != a.loop_config_sha256)
      throw ConfigError(a.loop_config + ": changed after `invdrive run` wrote it (its SHA-256 is " +
                        sha256File(a.loop_config) + ", the run's " + a.loop_config_sha256 + ")");
    o.loop = loopConfigFrom(a.loop_config);
    spec = loadScenario(a.target);
    net = std::make_unique<RoadNetwork>(RoadNetwork::load(spec.map_path));
    resolveAndCheck(spec, *net);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  o.out = a.out;
  o.seed = a.seed;
  o.log = a.log;
  o.video = a.video;
  o.video_every = a.video_every;
  return runOne(spec, *net, *planner, o);
}

int cmdTable(const std::vector<std::string>& results) {
  const std::vector<std::string> cols{
      "driving_score",     "route_completion", "success_rate", "collisions", "at_fault_collisions",
      "collisions_per_km", "off_road",         "wrong_way",    "red_light",  "progress_ratio",
      "min_ttc",           "comfort",          "cls"};
  std::string md = "| planner | suite | scenarios |";
  for (const auto& c : cols) md += " " + c + " |";
  md += " planner_ms_mean |\n|---|---|---|";
  for (size_t i = 0; i <= cols.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& path : results) {
    nlohmann::json j;
    try {
      j = readJsonFile(path);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return 2;
    }
    const auto& agg = j.at("aggregate");
    char buf[64];
    // A learned planner is named with its weights, so that ablations stay apart.
    std::string name = j.value("planner", "?");
    const auto weights = j.value("weights", nlohmann::json());
    if (weights.is_string() && !weights.get<std::string>().empty())
      name += " (" + std::filesystem::path(weights.get<std::string>()).stem().string() + ")";
    md += "| " + name + " | " + j.value("suite", "?") + " | " +
          std::to_string(agg.value("scenarios_ok", 0)) + " ok / " +
          std::to_string(agg.value("scenarios_error", 0)) + " failed |";
    for (const auto& c : cols) {
      const auto v = agg.value(c, nlohmann::json());
      if (v.is_number())
        std::snprintf(buf, sizeof buf, " %.3f |", v.get<double>());
      else
        std::snprintf(buf, sizeof buf, " – |");
      md += buf;
    }
    const auto ms =
        j.value("timing", nlohmann::json::object()).value("planner_ms_mean", nlohmann::json());
    if (ms.is_number())
      std::snprintf(buf, sizeof buf, " %.3f |", ms.get<double>());
    else
      std::snprintf(buf, sizeof buf, " – |");
    md += std::string(buf) + "\n";
  }
  std::printf("%s", md.c_str());
  return 0;
}

}  // namespace invd
