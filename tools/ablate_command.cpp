// invdrive ablate: every row of an ablation table (planner/configs/table2/table2.yaml) trained
// per training seed, scored open loop and closed loop, and tabulated. Each step is a child
// process of this binary (train, eval, run) with a done marker; a finished step is never redone.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>

#include "planner/invdriver/bench.h"
#include "planner/invdriver/fast/per_isa.h"
#include "sim/loop/config.h"
#include "sim/world/atomic_file.h"
#include "tools/ablate.h"
#include "tools/child_process.h"
#include "tools/commands.h"
#include "tools/report/results.h"
#include "tools/suite/stop_signals.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

// The row's model config: its YAML with the recipe's overrides on top, checked.
nlohmann::json rowModel(const AblationRow& row, const nlohmann::json& overrides) {
  nlohmann::json j = loadYamlAsJson(row.config);
  for (const auto& [k, v] : overrides.items()) j[k] = v;
  try {
    InvDriverConfig c = fromJson(j);
    validate(c);
    return toJson(c);
  } catch (const std::exception& e) {
    throw ConfigError(row.config + " (with recipe.overrides): " + e.what());
  }
}

// Every scenario of the suite has at least min_seeds seeds.
void checkSuite(const AblationClosedLoop& k) {
  std::string suite;
  std::map<std::string, int> seeds;
  for (const auto& job : planJobs(k.suite, -1, &suite)) ++seeds[job.name];
  for (const auto& [name, n] : seeds)
    if (n < k.min_seeds)
      throw ConfigError(k.suite + ": scenario " + name + " has " + std::to_string(n) +
                        " seed(s); closed_loop.min_seeds is " + std::to_string(k.min_seeds));
}

// OUT/speed.json (once): every row's whole planning call, round-robin in one run
// (benchRowCalls), on the recipe's thread count; the table reads it.
void writeRowSpeeds(const std::vector<std::pair<std::string, InvDriverConfig>>& rows, int threads,
                    const std::string& out) {
  const std::string path = out + "/speed.json";
  if (fs::exists(path)) return;
  constexpr int kIterations = 10;
  spdlog::info("ablate: timing a planning call of each of {} rows ({} threads)", rows.size(),
               threads);
  nlohmann::json j{{"threads", threads},
                   {"iterations", kIterations},
                   {"kernel_isa", kernelIsa()},
                   {"rows", nlohmann::json::object()}};
  try {
    for (const RowCallTiming& t : benchRowCalls(rows, threads, kIterations))
      j["rows"][t.name] = {{"call_ms", t.ms_mean}, {"call_ms_p95", t.ms_p95}};
  } catch (const std::exception& e) {  // the table is written without the speeds
    spdlog::warn("ablate: the row speeds were not measured: {}", e.what());
    return;
  }
  writeFileAtomically(path, j.dump(2) + "\n");
}

void add(std::vector<std::string>& args, const std::string& flag, double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  args.insert(args.end(), {flag, b});
}

class Steps {
 public:
  Steps(const AblationConfig& c, std::string out, std::string program)
      : c_(c),
        out_(std::move(out)),
        program_(std::move(program)),
        log_(out_ + "/ablate.log", std::ios::app) {}

  void note(const std::string& row, int seed, const std::string& step, const std::string& what) {
    log_ << row << " seed " << seed << " " << step << ": " << what << std::endl;
    spdlog::info("ablate: {} seed {}: {} {}", row, seed, step, what);
  }

  // Runs the step unless its marker exists; false when it failed (the reason is logged).
  bool step(const std::string& row, int seed, const std::string& name, const std::string& done,
            const std::vector<std::string>& args, const std::string& log, bool rc1_ok,
            const std::string& output) {
    if (fs::exists(done)) {
      note(row, seed, name, "done before, skipped");
      return true;
    }
    note(row, seed, name, "running (log " + log + ")");
    // Legs a stop signal ended count towards the step's time (a training resumes from its
    // checkpoint); a failed leg does not (its work is done again).
    const std::string stopped_legs = stoppedLegsPath(done);
    const nlohmann::json earlier =
        fs::exists(stopped_legs) ? readJsonFile(stopped_legs) : nlohmann::json::object();
    const double s_before = earlier.value("seconds", 0.0);
    const int legs = earlier.value("legs", 0) + 1;
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = runChild(program_, args, log, &stopped_);
    const double s =
        s_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stopped_) {
      writeFileAtomically(stopped_legs,
                          nlohmann::json{{"seconds", s}, {"legs", legs}}.dump(2) + "\n");
      note(row, seed, name,
           "stopped by signal " + std::to_string(stopped_) + "; run again to go on");
      return false;
    }
    if ((rc != 0 && !(rc1_ok && rc == 1)) || !fs::exists(output)) {
      note(row, seed, name, "failed with exit code " + std::to_string(rc) + "; see " + log);
      return false;
    }
    writeFileAtomically(
        done, nlohmann::json{{"seconds", s}, {"legs", legs}, {"exit_code", rc}}.dump(2) + "\n");
    fs::remove(stopped_legs);
    note(row, seed, name,
         "finished in " + std::to_string(int(s)) + " s" +
             (legs > 1 ? " (" + std::to_string(legs) + " legs)" : ""));
    return true;
  }

  // The recipe's BEV cache, written once from its cache_weights when missing (cache-features
  // writes it atomically: there means whole). True when there is nothing to do or it was written.
  bool bevCache() {
    const AblationRecipe& t = c_.recipe;
    if (t.bev_cache.empty() || fs::exists(t.bev_cache)) return true;
    if (t.cache_weights.empty()) {
      note("recipe", 0, "cache", "no such file " + t.bev_cache + " and no recipe.cache_weights");
      return false;
    }
    std::vector<std::string> args{"cache-features", "--weights", t.cache_weights, "--data",
                                  t.data,           "--out",     t.bev_cache};
    add(args, "--threads", t.threads);
    fs::remove(out_ + "/cache.done.json");  // the file it marked is gone
    return step("recipe", 0, "cache", out_ + "/cache.done.json", args, out_ + "/cache.log", false,
                t.bev_cache);
  }

  // The stop signal a step was interrupted by (then nothing more runs), or 0.
  int stopped() const { return stopped_; }

  bool rowSeed(const AblationRow& row, const std::string& model_yaml, int seed) {
    const AblationPaths p = ablationPaths(out_, row.name, seed);
    fs::create_directories(p.dir);
    const AblationRecipe& t = c_.recipe;
    std::vector<std::string> train{"train", "--config", model_yaml, "--data",
                                   t.data,  "--out",    p.weights,  "--resume"};
    add(train, "--seed", seed);
    add(train, "--steps", t.steps);
    add(train, "--batch", t.batch);
    add(train, "--warmup", t.warmup);
    add(train, "--stage1-steps", t.stage1_steps);
    add(train, "--lr", t.lr);
    add(train, "--eval-every", t.eval_every);
    add(train, "--threads", t.threads);
    add(train, "--checkpoint-minutes", t.checkpoint_minutes);
    if (t.oversample_turns != 1) add(train, "--oversample-turns", t.oversample_turns);
    if (t.oversample_braking != 1) add(train, "--oversample-braking", t.oversample_braking);
    if (t.oversample_stopping != 1) add(train, "--oversample-stopping", t.oversample_stopping);
    if (!t.validation.empty()) train.insert(train.end(), {"--eval", t.validation});
    if (!t.init.empty()) train.insert(train.end(), {"--init", t.init});
    if (!t.prior_from.empty()) train.insert(train.end(), {"--prior-from", t.prior_from});
    if (!t.init_parts.empty()) {
      std::string parts;
      for (const std::string& p : t.init_parts) parts += (parts.empty() ? "" : ",") + p;
      train.insert(train.end(), {"--init-parts", parts});
    }
    if (!t.bev_cache.empty()) train.insert(train.end(), {"--bev-cache", t.bev_cache});
    if (!step(row.name, seed, "train", p.train_done, train, p.train_log, false, p.weights))
      return false;
    const AblationOpenLoop& o = c_.open_loop;
    std::vector<std::string> eval{"eval", "--weights", p.weights,  "--data",
                                  o.data, "--out",     p.open_loop};
    add(eval, "--threads", o.threads);
    add(eval, "--max-samples", o.max_samples);
    if (!step(row.name, seed, "open-loop", p.open_loop_done, eval, p.open_loop_log, false,
              p.open_loop + "/open_loop.json"))
      return false;
    const AblationClosedLoop& k = c_.closed_loop;
    std::vector<std::string> run{"run",     k.suite, "--planner",   "invdriver", "--weights",
                                 p.weights, "--out", p.closed_loop, "--resume"};
    add(run, "--workers", k.workers);
    add(run, "--threads", k.threads);
    add(run, "--width", k.width);
    add(run, "--height", k.height);
    if (!k.loop_config.empty()) run.insert(run.end(), {"--loop-config", k.loop_config});
    // Exit code 1: the suite finished with failed runs, which score 0 (kept in the table).
    return step(row.name, seed, "closed-loop", p.closed_loop_done, run, p.closed_loop_log, true,
                p.closed_loop + "/results.json");
  }

 private:
  const AblationConfig& c_;
  std::string out_, program_;
  std::ofstream log_;
  int stopped_ = 0;
};

}  // namespace

std::string stoppedLegsPath(const std::string& done) {
  const std::string suffix = ".done.json";
  const bool marker = done.size() > suffix.size() &&
                      done.compare(done.size() - suffix.size(), suffix.size(), suffix) == 0;
  return (marker ? done.substr(0, done.size() - suffix.size()) : done) + ".stopped.json";
}

AblationPaths ablationPaths(const std::string& out, const std::string& row, int seed) {
  AblationPaths p;
  p.dir = (fs::path(out) / "rows" / row / ("seed-" + std::to_string(seed))).string();
  p.weights = p.dir + "/invdriver.pt";
  p.train_log = p.dir + "/train.log";
  p.train_done = p.dir + "/train.done.json";
  p.open_loop = p.dir + "/open_loop";
  p.open_loop_log = p.dir + "/open_loop.log";
  p.open_loop_done = p.dir + "/open_loop.done.json";
  p.closed_loop = p.dir + "/closed_loop";
  p.closed_loop_log = p.dir + "/closed_loop.log";
  p.closed_loop_done = p.dir + "/closed_loop.done.json";
  return p;
}

int cmdAblate(const std::string& file, const std::string& out, const std::string& program,
              bool dry_run) {
  AblationConfig c;
  std::vector<std::string> model_files;
  std::vector<std::pair<std::string, InvDriverConfig>> row_models;  // for the speed step
  try {
    c = loadAblation(file);
    checkSuite(c.closed_loop);
    const std::pair<const char*, std::string> folders[] = {
        {"recipe.data", c.recipe.data},
        {"recipe.validation", c.recipe.validation},
        {"open_loop.data", c.open_loop.data}};
    for (const auto& [key, dir] : folders)
      if (!dir.empty() && !fs::is_directory(dir)) {
        const std::string why = file + ": " + key + ": no such folder: " + dir +
                                " (build the split first, e.g. `invdrive dataset`)";
        if (!dry_run) throw ConfigError(why);
        spdlog::warn("{}", why);
      }
    for (const AblationRow& row : c.rows) {
      const nlohmann::json model = rowModel(row, c.recipe.overrides);
      row_models.emplace_back(row.name, fromJson(model));
      const fs::path dir = fs::path(out) / "rows" / row.name;
      // What the row was trained with: a changed config or recipe is refused, not mixed in.
      const nlohmann::json spec{{"model", model}, {"recipe", toJson(c)["recipe"]}};
      const std::string spec_path = (dir / "spec.json").string();
      if (fs::exists(spec_path) && readJsonFile(spec_path) != spec)
        throw ConfigError(out + ": row " + row.name +
                          " was started with another config or "
                          "recipe (" +
                          spec_path + "); use a new --out or remove that row's folder");
      model_files.push_back((dir / "model.yaml").string());  // JSON, which YAML reads
      if (dry_run) continue;
      fs::create_directories(dir);
      writeFileAtomically(spec_path, spec.dump(2) + "\n");
      writeFileAtomically(model_files.back(), model.dump(2) + "\n");
    }
    if (!dry_run) writeFileAtomically(out + "/ablation.json", toJson(c).dump(2) + "\n");
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  spdlog::info("ablate: {} rows x {} training seeds -> {}", c.rows.size(), c.seeds.size(), out);
  // Seed-major, the full row first at each seed: a partial table has every row at the first
  // seed before any row's second, and each finished row has the full model to be compared with.
  std::vector<size_t> order(c.rows.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_partition(order.begin(), order.end(),
                        [&c](size_t i) { return c.rows[i].name == c.full; });
  if (dry_run) {
    if (!c.recipe.bev_cache.empty())
      std::printf("BEV cache %s: %s\n", c.recipe.bev_cache.c_str(),
                  fs::exists(c.recipe.bev_cache) ? "there" : "to write");
    for (int seed : c.seeds)
      for (size_t i : order) {
        const AblationRow& row = c.rows[i];
        const AblationPaths p = ablationPaths(out, row.name, seed);
        auto state = [](const std::string& done) { return fs::exists(done) ? "done" : "to do"; };
        std::printf("%s seed %d: train %s, open loop %s, closed loop %s\n", row.name.c_str(), seed,
                    state(p.train_done), state(p.open_loop_done), state(p.closed_loop_done));
      }
    return 0;
  }
  Steps steps(c, out, program);
  if (!steps.bevCache()) return steps.stopped() ? stoppedExitCode(steps.stopped()) : 1;
  bool ok = true;
  for (int seed : c.seeds)
    for (size_t i : order) {
      if (steps.stopped()) break;
      if (!steps.rowSeed(c.rows[i], model_files[i], seed)) ok = false;
      writeAblationOutputs(ablationTable(c, out), out);
    }
  if (!steps.stopped()) writeRowSpeeds(row_models, c.recipe.threads, out);
  writeAblationOutputs(ablationTable(c, out), out);
  spdlog::info("ablate: table {}/table2.md, chart {}/table2.png, page {}/report.html", out, out,
               out);
  if (steps.stopped()) return stoppedExitCode(steps.stopped());
  return ok ? 0 : 1;
}

}  // namespace invd
