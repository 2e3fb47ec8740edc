// invdrive dagger: rounds of on-policy collection with a teacher, aggregation, fine-tuning and
// closed-loop scoring (DAgger with the privileged planner as teacher), resumable per round.
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "planner/dataset.h"
#include "planner/invdriver/train/distributed.h"
#include "planner/invdriver/train/train.h"
#include "tools/commands.h"
#include "tools/report/results.h"
#include "tools/suite/stop_signals.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

// DIR/shards of the round: links to the expert shards and to every round's so far.
void aggregate(const DaggerConfig& c, const fs::path& out, int round, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir / "shards");
  auto link = [&](const std::string& from, const std::string& prefix) {
    for (const auto& shard : listShards(from)) {
      const fs::path target = fs::absolute(shard);
      fs::create_symlink(target, dir / "shards" / (prefix + target.filename().string()));
    }
  };
  if (!c.expert_data.empty()) link(c.expert_data, "expert-");
  for (int k = 0; k <= round; ++k)
    link((out / ("round-" + std::to_string(k)) / "data").string(), "r" + std::to_string(k) + "-");
}

int score(const DaggerConfig& c, const std::string& weights, const fs::path& dir,
          const std::string& program) {
  RunArgs r;
  r.target = c.eval_suite;
  r.planner = "invdriver";
  r.weights = weights;
  r.out = dir.string();
  r.workers = c.workers;
  r.threads = c.threads;
  r.resume = true;
  const int rc = cmdRun(r, program);
  if (rc > 128) return rc;  // a stop signal: the suite kept what finished
  return rc == 2 ? 2 : 0;   // failed runs are scored (0), not a reason to stop
}

// beta < 0: the initial weights, before any round.
nlohmann::json roundRow(const std::string& label, double beta, const fs::path& round_dir) {
  nlohmann::json row{{"round", label}, {"beta", beta >= 0 ? nlohmann::json(beta) : nullptr}};
  const fs::path results = round_dir / "closed-eval/results.json";
  if (fs::exists(results)) {
    const auto agg = readJsonFile(results).at("aggregate");
    for (const char* k : {"driving_score", "success_rate", "route_completion", "collisions",
                          "at_fault_collisions", "off_road", "scenarios_ok", "scenarios_error"})
      row[k] = agg.value(k, nlohmann::json());
  }
  const fs::path index = round_dir / "data/index.json";
  if (fs::exists(index)) row["samples"] = readJsonFile(index).value("samples", 0);
  return row;
}

void plotRounds(const nlohmann::json& rows, const std::string& png) {
  const int w = 720, h = 400, left = 60, right = 160, top = 30, bottom = 50;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const int n = int(rows.size());
  auto px = [&](int i) { return left + (n > 1 ? (w - left - right) * i / (n - 1) : 0); };
  auto py = [&](double v) { return top + int((h - top - bottom) * (1.0 - v)); };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  for (int t = 0; t <= 4; ++t) {
    const double v = 0.25 * t;
    cv::line(img, {left, py(v)}, {w - right, py(v)}, {225, 225, 225});
    cv::putText(img, cv::format("%.2f", v), {10, py(v) + 4}, font, 0.4, {80, 80, 80});
  }
  const std::pair<const char*, cv::Scalar> series[] = {{"driving_score", {40, 40, 200}},
                                                       {"success_rate", {20, 140, 20}}};
  int legend = 0;
  for (const auto& [key, colour] : series) {
    cv::Point last(-1, -1);
    for (int i = 0; i < n; ++i) {
      const auto v = rows[size_t(i)].value(key, nlohmann::json());
      if (!v.is_number()) continue;
      const cv::Point p(px(i), py(v.get<double>()));
      cv::circle(img, p, 4, colour, cv::FILLED);
      if (last.x >= 0) cv::line(img, last, p, colour, 2, cv::LINE_AA);
      last = p;
    }
    cv::putText(img, key, {w - right + 10, top + 20 + 20 * legend++}, font, 0.45, colour);
  }
  for (int i = 0; i < n; ++i)
    cv::putText(img, rows[size_t(i)].value("round", std::string()), {px(i) - 12, h - 20}, font, 0.4,
                {60, 60, 60});
  cv::putText(img, "closed-loop score by DAgger round", {left, 20}, font, 0.5, {0, 0, 0});
  cv::imwrite(png, img);
}

std::string fmtCell(const nlohmann::json& v) {
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return cv::format("%.3f", v.get<double>());
  return "–";
}

void writeTable(const nlohmann::json& rows, const fs::path& out) {
  std::string md =
      "| round | beta | samples | driving_score | success_rate | route_completion | "
      "collisions | at_fault_collisions | off_road | failed |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : rows) {
    md += "| " + r.value("round", std::string()) + " | " + fmtCell(r["beta"]) + " | " +
          fmtCell(r.value("samples", nlohmann::json())) + " |";
    for (const char* k : {"driving_score", "success_rate", "route_completion", "collisions",
                          "at_fault_collisions", "off_road", "scenarios_error"})
      md += " " + fmtCell(r.value(k, nlohmann::json())) + " |";
    md += "\n";
  }
  writeFileAtomically((out / "dagger.md").string(), md);
  writeFileAtomically((out / "dagger.json").string(), rows.dump(2) + "\n");
  plotRounds(rows, (out / "dagger.png").string());
}

fs::path roundDir(const fs::path& out, int round) {
  return out / ("round-" + std::to_string(round));
}

// The fine-tuning of round `round`, the same on every rank: from the last round's weights, on
// the round's aggregate.
TrainOptions fineTuning(const DaggerConfig& c, const InvDriverConfig& model, const fs::path& out,
                        int round) {
  TrainOptions o;
  o.config_path = c.model_config;
  o.model = model;
  o.data_dir = (roundDir(out, round) / "train").string();
  o.eval_dir = c.validation_data;
  o.out = (roundDir(out, round) / "invdriver.pt").string();
  o.init_from =
      round == 0 ? c.initial_weights : (roundDir(out, round - 1) / "invdriver.pt").string();
  o.resume = true;
  o.seed = uint64_t(round);
  o.steps = c.steps;
  o.batch_size = c.batch;
  o.lr = c.lr;
  o.warmup_steps = c.warmup;
  o.eval_every = 0;
  o.threads = std::max(1, c.workers * c.threads);
  o.oversampling.turns = c.oversample_turns;
  o.oversampling.braking = c.oversample_braking;
  o.oversampling.stopping = c.oversample_stopping;
  if (c.bev_cache) o.bev_cache = (roundDir(out, round) / "train.bevcache").string();
  o.stop_signal = [] { return takeStopSignal(); };
  return o;
}

// A data-parallel DAgger: rank 0 runs the rounds and, through `control` (a group whose
// collectives may wait for a whole collection and scoring), tells the other ranks when to join
// the fine-tuning of a round on `training`, that it is done, or that it failed.
struct DaggerRanks {
  std::unique_ptr<TrainingGroup> training, control;
  static constexpr int64_t kDone = 0, kTrainRound = 100;  // < 0: rank 0's exit code, negated
};

// Ranks other than 0: fine-tune each round rank 0 announces, until it says done or failed.
int followRankZero(const DaggerConfig& c, const InvDriverConfig& model, const fs::path& out,
                   DaggerRanks& ranks) {
  for (;;) {
    const int64_t message = ranks.control->sum(0);
    if (message == DaggerRanks::kDone) return 0;
    if (message < 0) {
      spdlog::error("dagger: rank 0 stopped with exit code {} (its log says why)", -message);
      return int(-message);
    }
    const int round = int(message - DaggerRanks::kTrainRound);
    spdlog::info("dagger round {}: fine-tuning as rank {} of {}", round, ranks.training->rank(),
                 ranks.training->size());
    TrainOptions o = fineTuning(c, model, out, round);
    o.group = ranks.training.get();
    TrainSummary sum;
    const int rc = train(o, &sum);
    if (sum.signal) return stoppedExitCode(sum.signal);
    if (rc != 0 || !sum.finished) return 1;
  }
}

int runRounds(const DaggerConfig& c, const InvDriverConfig& model, int rounds, const fs::path& out,
              const std::string& program, DaggerRanks* ranks) {
  const std::string out_dir = out.string();
  fs::create_directories(out);
  nlohmann::json rows = nlohmann::json::array();
  spdlog::info("dagger: scoring the initial weights {}", c.initial_weights);
  if (const int rc = score(c, c.initial_weights, out / "initial/closed-eval", program); rc != 0)
    return rc;
  rows.push_back(roundRow("initial", -1.0, out / "initial"));
  writeTable(rows, out);
  std::string weights = c.initial_weights;
  for (int r = 0; r < rounds; ++r) {
    const fs::path dir = out / ("round-" + std::to_string(r));
    const double beta = c.beta * std::pow(c.beta_decay, r);
    spdlog::info("dagger round {}/{}: collect (beta {:.3f}), aggregate, fine-tune, score", r + 1,
                 rounds, beta);
    const fs::path index = dir / "data/index.json";  // an interrupted collection goes on
    if (!fs::exists(index) || readJsonFile(index.string()).contains("interrupted")) {
      DatasetArgs d;
      d.target = c.collect_suite;
      d.out = (dir / "data").string();
      d.workers = c.workers;
      d.resume = true;
      d.drive = "invdriver";
      d.weights = weights;
      d.teacher = c.teacher;
      d.beta = beta;
      d.perturb = c.perturb;
      d.threads = c.threads;
      d.no_images = groundTruthPerception(model);  // the learner reads the scene, not images
      if (const int rc = cmdDataset(d, program); rc != 0) return rc > 128 ? rc : 2;
    }
    const fs::path next = dir / "invdriver.pt";
    if (!fs::exists(dir / "trained.json")) {
      aggregate(c, out, r, dir / "train");
      TrainOptions o = fineTuning(c, model, out, r);
      if (c.bev_cache && !fs::exists(o.bev_cache)) {  // written atomically: there means whole
        CacheFeaturesArgs a;
        a.weights = weights;
        a.data = o.data_dir;
        a.out = o.bev_cache;
        a.threads = o.threads;
        a.batch = 8;
        spdlog::info("dagger round {}: caching the aggregate's BEV features with {}", r, weights);
        if (const int rc = cmdCacheFeatures(a); rc != 0) return rc;
      }
      if (ranks) {
        ranks->control->sum(DaggerRanks::kTrainRound + r);
        o.group = ranks->training.get();
      }
      TrainSummary sum;
      const int rc = train(o, &sum);
      if (sum.signal) {
        spdlog::warn("dagger round {}: stopped by signal {} at step {}; run again to go on", r,
                     sum.signal, sum.step);
        return stoppedExitCode(sum.signal);
      }
      if (rc != 0 || !sum.finished) {
        spdlog::error("dagger round {}: fine-tuning stopped at step {}", r, sum.step);
        return 1;
      }
      writeFileAtomically((dir / "trained.json").string(),
                          nlohmann::json{{"steps", sum.step},
                                         {"val_total", sum.val_total},
                                         {"samples_per_s", sum.samples_per_s},
                                         {"init_from", weights}}
                                  .dump(2) +
                              "\n");
      if (c.bev_cache) fs::remove(o.bev_cache);  // gigabytes; the next round caches its own
    }
    if (const int rc = score(c, next.string(), dir / "closed-eval", program); rc != 0) return rc;
    rows.push_back(roundRow(std::to_string(r), beta, dir));
    writeTable(rows, out);
    weights = next.string();
  }
  spdlog::info("dagger: {} round(s); table {}/dagger.md, plot {}/dagger.png, weights {}", rounds,
               out_dir, out_dir, weights);
  return 0;
}

}  // namespace

int cmdDagger(const std::string& config_path, int rounds, const std::string& out_dir,
              const std::string& program, bool dist, const std::string& dist_store) {
  DaggerConfig c;
  InvDriverConfig model;
  DaggerRanks ranks;
  try {
    c = loadDaggerConfig(config_path);
    model = loadInvDriverConfig(c.model_config);
    if (!c.expert_data.empty() && listShards(c.expert_data).empty())
      throw ConfigError(config_path + ": expert_data: no shards in " + c.expert_data);
    if (c.bev_cache && groundTruthPerception(model))
      throw ConfigError(config_path + ": bev_cache: " + c.model_config +
                        " is a ground-truth-perception model; BEV features need cameras");
    if (dist) {  // two groups: the fine-tuning's, and rank 0's messages (port + 1, store.control)
      DistributedOptions d = distributedFromEnvironment();
      d.file_store = dist_store;
      DistributedOptions k = d;
      k.master_port = d.master_port + 1;
      if (!k.file_store.empty()) k.file_store += ".control";
      k.timeout_s = 7 * 86400;  // a message waits for rank 0's collection and scoring
      spdlog::info("dagger: rank {} of {}", d.rank, d.world_size);
      ranks.training = std::make_unique<TrainingGroup>(d);
      ranks.control = std::make_unique<TrainingGroup>(k);
    }
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return dist && !dynamic_cast<const ConfigError*>(&e) ? 1 : 2;
  }
  try {
    if (dist && ranks.control->rank() != 0) return followRankZero(c, model, out_dir, ranks);
    const int rc = runRounds(c, model, rounds, out_dir, program, dist ? &ranks : nullptr);
    if (dist) ranks.control->sum(rc == 0 ? DaggerRanks::kDone : -std::max(rc, 1));
    return rc;
  } catch (const std::exception& e) {  // a collective failed: a rank died or timed out
    spdlog::error("dagger: {}", e.what());
    return 1;
  }
}

}  // namespace invd
