// invdrive train / eval and the InVDriver planner for run: the commands that reach LibTorch
// (kept in this one file so the other tools compile without its headers).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "planner/invdriver/eval/open_loop.h"
#include "planner/invdriver/learned_planners.h"
#include "planner/invdriver/train/bev_cache.h"
#include "planner/invdriver/train/distributed.h"
#include "planner/invdriver/train/train.h"
#include "sim/loop/config.h"
#include "tools/commands.h"
#include "tools/python_planner.h"
#include "tools/suite/stop_signals.h"

namespace invd {

InvDriverConfig loadInvDriverConfig(const std::string& path) {
  try {
    InvDriverConfig c = fromJson(loadYamlAsJson(path));
    validate(c);
    return c;
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

std::unique_ptr<Planner> makePlanner(const std::string& name, const std::string& weights,
                                     const CameraRig& rig, int threads) {
  PlannerOptions o;
  o.weights = weights;
  o.rig = rig;
  o.threads = threads;
  o.learned = makeLearnedPlanner;
  o.extension = makePythonPlannerByName;
  return makePlanner(name, o);
}

void checkWeights(const std::string& planner, const std::string& weights, const CameraRig& rig) {
  auto firstLine = [](const std::string& s) { return s.substr(0, s.find('\n')); };
  try {
    makePlanner(planner, weights, rig, 1);
  } catch (const ConfigError&) {
    throw;
  } catch (const c10::Error& e) {
    throw ConfigError(weights + ": not a usable " + planner +
                      " checkpoint: " + firstLine(e.what_without_backtrace()));
  } catch (const std::exception& e) {
    throw ConfigError(weights + ": not a usable " + planner +
                      " checkpoint: " + firstLine(e.what()));
  }
}

int cmdTrain(const TrainArgs& a) {
  TrainOptions o;
  try {
    if (!a.ego_mlp) o.model = loadInvDriverConfig(a.config);
    // The ego MLP's config (planner/configs/ego-mlp*.yaml) is optional: defaults otherwise.
    if (a.ego_mlp && !a.config.empty()) {
      const auto j = loadYamlAsJson(a.config);
      try {
        o.ego_mlp_config = egoMlpConfigFromJson(j);
      } catch (const std::exception& e) {
        throw std::runtime_error(a.config + ": " + e.what());
      }
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  if (listShards(a.data).empty()) {
    spdlog::error("{}: no shards (run invdrive dataset first)", a.data);
    return 2;
  }
  o.config_path = a.config;
  o.ego_mlp = a.ego_mlp;
  o.data_dir = a.data;
  o.eval_dir = a.eval;
  o.out = a.out;
  o.threads = a.threads;
  o.seed = uint64_t(a.seed);
  o.resume = a.resume;
  o.init_from = a.init;
  o.init_parts = a.init_parts;
  o.prior_from = a.prior_from;
  o.bev_cache = a.bev_cache;
  o.batch_size = a.batch;
  o.steps = a.steps;
  o.lr = a.lr;
  o.warmup_steps = a.warmup;
  o.stage1_steps = a.stage1_steps;
  o.oversampling.turns = a.oversample_turns;
  o.oversampling.braking = a.oversample_braking;
  o.oversampling.stopping = a.oversample_stopping;
  o.eval_every = a.eval_every;
  o.time_budget_minutes = a.time_budget;
  o.checkpoint_minutes = a.checkpoint_minutes;
  o.stop_signal = [] { return takeStopSignal(); };
  std::unique_ptr<TrainingGroup> group;
  if (a.dist) {
    try {
      DistributedOptions d = distributedFromEnvironment();
      d.file_store = a.dist_store;
      spdlog::info("train: rank {} of {}, rendezvous {}", d.rank, d.world_size,
                   d.file_store.empty() ? d.master_addr + ":" + std::to_string(d.master_port)
                                        : d.file_store);
      group = std::make_unique<TrainingGroup>(d);
    } catch (const std::invalid_argument& e) {
      spdlog::error("{}", e.what());
      return 2;
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return 1;
    }
    o.group = group.get();
  }
  TrainSummary summary;
  int rc = 1;
  try {
    rc = train(o, &summary);
  } catch (const std::exception& e) {  // a collective failed: another rank died or timed out
    if (std::filesystem::exists(a.out))
      spdlog::error("train: {}; the last checkpoint ({}) is kept", e.what(), a.out);
    else
      spdlog::error("train: {}; no checkpoint was written yet ({})", e.what(), a.out);
    return 1;
  }
  spdlog::info("train: step {} of {} ({}), {:.2f} samples/s, checkpoint {}", summary.step, a.steps,
               summary.finished ? "finished" : "stopped", summary.samples_per_s, a.out);
  return summary.signal ? stoppedExitCode(summary.signal) : rc;
}

int cmdCheckpointConfig(const CheckpointConfigArgs& a) {
  try {
    nlohmann::json j;
    try {
      j = toJson(readCheckpointConfig(a.weights));
    } catch (const std::exception& e) {
      throw ConfigError(a.weights + ": not an InVDriver checkpoint: " + e.what());
    }
    if (a.set.empty()) {
      std::printf("%s\n", j.dump(2).c_str());
      return 0;
    }
    if (a.out.empty()) throw ConfigError("checkpoint-config: --set needs --out");
    for (const std::string& kv : a.set) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw ConfigError("checkpoint-config: --set '" + kv + "' is not KEY=VALUE");
      nlohmann::json value;
      try {
        value = nlohmann::json::parse(kv.substr(eq + 1));
      } catch (const nlohmann::json::exception&) {
        value = kv.substr(eq + 1);  // a bare word is a string
      }
      std::string pointer = "/" + kv.substr(0, eq);
      std::replace(pointer.begin(), pointer.end(), '.', '/');
      j[nlohmann::json::json_pointer(pointer)] = value;
    }
    rewriteCheckpointConfig(a.weights, fromJson(j), a.out);
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", a.weights, e.what());
    return 2;
  }
  spdlog::info("{} -> {}", a.weights, a.out);
  return 0;
}

int cmdEval(const EvalArgs& a) {
  EvalOptions o;
  o.weights = a.weights;
  o.ego_mlp_weights = a.ego_mlp_weights;
  o.data_dir = a.data;
  o.out_dir = a.out;
  o.threads = a.threads;
  o.max_samples = a.max_samples;
  if (listShards(a.data).empty()) {
    spdlog::error("{}: no shards", a.data);
    return 2;
  }
  return evaluate(o) == 0 ? 0 : 2;
}

int cmdCacheFeatures(const CacheFeaturesArgs& a) {
  if (listShards(a.data).empty()) {
    spdlog::error("{}: no shards", a.data);
    return 2;
  }
  BevCacheOptions o;
  o.weights = a.weights;
  o.data_dir = a.data;
  o.out = a.out;
  o.threads = a.threads;
  o.batch_size = a.batch;
  o.stop_signal = [] { return takeStopSignal(); };  // seen where main blocked them (dagger)
  const int rc = writeBevCache(o);
  return rc == 0 || rc > 128 ? rc : 2;
}

}  // namespace invd
