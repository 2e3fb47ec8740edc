#include "planner/invdriver/train/train.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <unordered_map>

#include "planner/invdriver/runtime.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/bev_cache.h"
#include "planner/invdriver/train/dataset_index.h"
#include "planner/invdriver/train/dense_metrics.h"
#include "planner/invdriver/train/distributed.h"
#include "planner/invdriver/train/loss_log.h"
#include "planner/invdriver/train/oversampling.h"
#include "planner/invdriver/train/previous_keyframe.h"
#include "planner/invdriver/train/train_state.h"
#include "planner/invdriver/train/trainee.h"
#include "sim/world/atomic_file.h"

namespace invd {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = long(std::lround(s));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

// A validation sample copied out of its shard (its rig plus this one sample).
std::vector<std::shared_ptr<Shard>> validationSamples(const std::string& dir, size_t n) {
  std::vector<std::shared_ptr<Shard>> out;
  if (dir.empty() || n == 0) return out;
  ShardDataset eval(dir, /*preload=*/false);
  for (size_t i : eval.evenSubset(n)) {
    const SampleHandle h = eval.get(i);
    auto s = std::make_shared<Shard>();
    s->scenario = h.shard->scenario;
    s->seed = h.shard->seed;
    s->map = h.shard->map;
    s->rig = h.shard->rig;
    s->samples.push_back(*h.sample);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::string trainStatePath(const std::string& out) { return out + ".train.pt"; }

std::string lossLogPath(const std::string& out, const std::string& ext) {
  const fs::path p(out);
  return (p.parent_path() / (p.stem().string() + ".loss." + ext)).string();
}

double learningRate(const TrainOptions& o, int step) {
  const double floor = o.lr * o.min_lr_ratio;
  const double progress = o.steps > 0 ? std::min(1.0, double(step) / double(o.steps)) : 1.0;
  double lr = floor + (o.lr - floor) * 0.5 * (1 + std::cos(M_PI * progress));
  if (step < o.warmup_steps && o.warmup_steps > 0)
    lr *= o.warmup_ratio + (1 - o.warmup_ratio) * double(step) / double(o.warmup_steps);
  return lr;
}

int train(const TrainOptions& o, TrainSummary* summary) {
  TrainSummary local;
  TrainSummary& sum = summary ? *summary : local;
  sum = TrainSummary{};
  const auto t_start = Clock::now();
  auto fail = [](const std::string& msg) {
    std::cerr << "train: " << msg << "\n";
    return 1;
  };
  if (o.out.empty()) return fail("no output checkpoint path");
  const int rank = o.group ? o.group->rank() : 0, world = o.group ? o.group->size() : 1;
  const bool lead = rank == 0;  // writes the checkpoint, its state, the log and progress
  const bool quiet = o.quiet || !lead;
  if (o.batch_size <= 0 || o.steps <= 0) return fail("batch_size and steps must be positive");
  torch::set_num_threads(std::max(1, o.threads));
  retainFreedMemory();  // reuse freed activations instead of page-faulting fresh ones every step

  // Model first, from the seed: a fresh run and a resumed one build it identically.
  torch::manual_seed(o.seed);
  std::unique_ptr<Trainee> trainee;
  InvDriverConfig batch_cfg = o.model;
  try {
    if (o.ego_mlp) {
      trainee = makeEgoMlpTrainee(o.ego_mlp_config);
      batch_cfg.plan_points = o.ego_mlp_config.future_steps;
    } else {
      trainee = makeInvDriverTrainee(o.model);
    }
  } catch (const std::exception& e) {
    return fail(std::string("cannot build the model: ") + e.what());
  }
  torch::nn::Module& module = trainee->module();
  auto params = module.parameters();
  torch::optim::AdamW optimizer(params,
                                torch::optim::AdamWOptions(o.lr).weight_decay(o.weight_decay));

  ShardDataset data(o.data_dir, o.preload);
  if (data.size() == 0) return fail("no samples under " + o.data_dir + "/shards");
  if (o.oversampling.active() && !o.preload) return fail("oversampling needs preloaded shards");
  const SamplePool pool =
      o.oversampling.active() ? oversampledPool(data, o.oversampling) : SamplePool{};
  const size_t epoch_size = o.oversampling.active() ? pool.indices.size() : data.size();
  if (o.oversampling.active() && !quiet)
    std::cerr << "train: oversampling " << pool.turn_samples << " turn samples x"
              << o.oversampling.turns << ", " << pool.braking_samples << " braking samples x"
              << o.oversampling.braking << ", " << pool.stopping_samples << " stopping samples x"
              << o.oversampling.stopping << ": " << epoch_size << " draws per epoch from "
              << data.size() << " samples\n";
  const bool temporal = !o.ego_mlp && o.model.temporal_bev;
  if (temporal && o.bev_cache.empty())
    return fail(
        "temporal_bev trains on a BEV cache (bev_cache), which holds every previous "
        "keyframe's features");
  std::unique_ptr<BevCache> cache;
  if (!o.bev_cache.empty()) {
    if (o.ego_mlp || groundTruthPerception(o.model))
      return fail("a BEV cache needs a camera-perception InVDriver");
    try {
      cache = std::make_unique<BevCache>(o.bev_cache, data, o.model);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
    if (!quiet)
      std::cerr << "train: the BEV features come from " << o.bev_cache
                << ": the backbone, depth head, BEV encoder and dense heads stay as loaded\n";
  }
  std::vector<std::shared_ptr<Shard>> val;
  try {
    val = validationSamples(o.eval_dir, size_t(std::max(0, o.eval_samples)));
  } catch (const std::exception& e) {
    return fail(std::string("validation split: ") + e.what());
  }
  const fs::path out_path(o.out);
  if (out_path.has_parent_path()) fs::create_directories(out_path.parent_path());
  const std::string csv = lossLogPath(o.out, "csv");
  const std::string png = lossLogPath(o.out, "png");
  const std::string sidecar = trainStatePath(o.out);

  const TrainRun run{o, *trainee, data.size(), epoch_size};

  // Resume.
  int step = 0;
  double prior_seconds = 0;
  if (o.resume && fs::exists(sidecar)) {
    try {
      const std::string why = resumeTrainState(sidecar, run, optimizer, &step, &prior_seconds);
      if (!why.empty()) return fail(why);
      if (!quiet) std::cerr << "train: resumed " << sidecar << " at step " << step << "\n";
    } catch (const std::exception& e) {
      return fail("cannot resume from " + sidecar + ": " + e.what());
    }
  } else if (o.resume && lead) {
    std::cerr << "train: no resume state at " << sidecar << "; starting from step 0\n";
  }
  if (step == 0) {
    const std::string why =
        loadStartingWeights(*trainee, o.init_from, o.init_parts, o.prior_from, quiet);
    if (!why.empty()) return fail(why);
  }
  if (o.group) {  // every rank starts from rank 0's weights (and buffers)
    std::vector<torch::Tensor> state = params;
    for (const auto& b : module.buffers()) state.push_back(b);
    o.group->broadcastFromRankZero(state);
  }
  sum.start_step = step;
  sum.step = step;
  std::unique_ptr<LossLog> log;
  if (lead) log = std::make_unique<LossLog>(csv, trainee->terms(), step);

  // Checkpoints and their sidecars are replaced atomically (sim/world/atomic_file.h).
  auto checkpoint = [&](int at) {
    if (!lead) return;
    const double secs = prior_seconds + seconds(t_start, Clock::now());
    replaceFileAtomically(o.out, [&](const std::string& p) { trainee->save(p); });
    saveTrainState(sidecar, run, optimizer, at, secs);
    plotLossCsv(csv, png);
  };

  // The validation losses, and the dense metrics (dense_metrics.h) where the model has them,
  // printed, appended to STEM.val.csv and drawn in STEM.val.png.
  const std::string val_stem = (out_path.parent_path() / out_path.stem()).string();
  std::unique_ptr<ValidationLog> val_log;
  if (lead) val_log = std::make_unique<ValidationLog>(val_stem + ".val.csv", step);
  auto validation = [&](int at) -> std::pair<double, double> {
    if (val.empty() || !lead) return {-1, -1};
    torch::NoGradGuard no_grad;
    module.eval();
    double total = 0, plan = 0;
    size_t n = 0;
    std::map<std::string, double> counts;
    for (size_t i = 0; i < val.size(); i += size_t(o.batch_size)) {
      std::vector<SampleRef> refs;
      for (size_t j = i; j < std::min(val.size(), i + size_t(o.batch_size)); ++j)
        refs.emplace_back(val[j].get(), &val[j]->samples[0]);
      const LossTerms t =
          trainee->validationLosses(makeBatch(refs, batch_cfg, trainee->needsImages()), &counts);
      total += t.at("total").item<double>() * double(refs.size());
      if (t.count("plan_l1")) plan += t.at("plan_l1").item<double>() * double(refs.size());
      n += refs.size();
    }
    module.train();
    const auto metrics = denseMetrics(counts);
    if (!metrics.empty()) {
      val_log->row(at, metrics);
      plotValidationCsv(val_stem + ".val.csv", val_stem + ".val.png");
      std::string line;
      for (const auto& kv : metrics)
        line += " " + kv.first + " " + std::to_string(kv.second).substr(0, 6);
      if (!quiet) std::fprintf(stderr, "[train] step %d val%s\n", at, line.c_str());
    }
    return {total / double(n), plan / double(n)};
  };

  // The epoch orders in use (a batch may straddle two epochs).
  std::unordered_map<uint64_t, std::vector<size_t>> orders;
  auto indexAt = [&](uint64_t k) {
    const uint64_t epoch = k / epoch_size;
    auto it = orders.find(epoch);
    if (it == orders.end()) {
      if (orders.size() >= 2) orders.clear();
      it = orders
               .emplace(epoch, o.oversampling.active() ? shuffledPool(pool.indices, o.seed, epoch)
                                                       : data.epochOrder(o.seed, epoch))
               .first;
    }
    return it->second[size_t(k % epoch_size)];
  };

  const auto loop_start = Clock::now();
  auto last_ckpt = loop_start;
  int window_samples = 0, window_steps = 0;
  double window_secs = 0, busy_secs = 0, sps = 0;
  std::map<std::string, double> window_sum;  // loss terms summed since the last progress line
  int done_samples = 0;
  std::string stop_reason;
  module.train();
  while (step < o.steps) {
    if (o.stop_after_steps >= 0 && step >= o.stop_after_steps) stop_reason = "stop_after_steps";
    if (o.time_budget_minutes > 0 && seconds(t_start, Clock::now()) >= 60 * o.time_budget_minutes)
      stop_reason = "time budget";
    if (o.stop_signal && (sum.signal = o.stop_signal()) != 0)
      stop_reason = "signal " + std::to_string(sum.signal);
    // The ranks stop together: a rank's reason (a signal, its clock) is everyone's.
    if (o.group && o.group->sum(stop_reason.empty() ? 0 : 1) > 0 && stop_reason.empty())
      stop_reason = "another rank stopped";
    if (!stop_reason.empty()) break;
    const auto t0 = Clock::now();
    const double lr = learningRate(o, step);
    for (auto& g : optimizer.param_groups())
      static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr);
    std::vector<SampleHandle> handles;
    std::vector<SampleRef> refs;
    std::vector<size_t> indices;
    for (int j = 0; j < o.batch_size; ++j) {
      indices.push_back(indexAt(globalSampleIndex(step, j, o.batch_size, rank, world)));
      handles.push_back(data.get(indices.back()));
      refs.push_back(handles.back().ref());
    }
    const bool plan_losses = step >= o.stage1_steps;
    LossTerms terms;
    try {
      Batch batch = makeBatch(refs, batch_cfg, trainee->needsImages() && !cache);
      if (cache) batch.input.bev = cache->read(indices);
      if (temporal) addCachedPreviousBev(*cache, indices, previousKeyframes(refs), &batch.input);
      terms = trainee->losses(batch, plan_losses);
    } catch (const std::exception& e) {
      return fail("step " + std::to_string(step + 1) + ": " + e.what());
    }
    std::map<std::string, double> values;
    for (const auto& kv : terms) values[kv.first] = kv.second.item<double>();
    if (!std::isfinite(values["total"]) && !o.group) {  // in a group: the gradient check below
      std::cerr << "train: stopping: the loss is not finite at step " << step + 1 << " (";
      for (const auto& kv : values) std::cerr << " " << kv.first << "=" << kv.second;
      std::cerr << " ); nothing saved, the last checkpoint (" << o.out << ") is kept\n";
      return 2;
    }
    optimizer.zero_grad();
    terms.at("total").backward();
    if (o.group) {
      try {
        o.group->averageGradients(params);
      } catch (const std::exception& e) {
        return fail(std::string(e.what()) + "; the last checkpoint (" + o.out + ") is kept");
      }
    }
    const double gnorm =
        torch::nn::utils::clip_grad_norm_(params, o.grad_clip > 0 ? o.grad_clip : 1e30);
    if (!std::isfinite(gnorm)) {
      std::cerr << "train: stopping: the gradient norm is not finite at step " << step + 1
                << " (loss " << values["total"] << "); nothing saved, the last checkpoint ("
                << o.out << ") is kept\n";
      return 2;
    }
    optimizer.step();
    ++step;
    const double dt = seconds(t0, Clock::now());
    busy_secs += dt;
    window_secs += dt;
    window_samples += o.batch_size;
    done_samples += o.batch_size;
    sps = window_secs > 0 ? window_samples / window_secs : 0;

    double val_total = -1, val_plan = -1;
    if ((o.eval_every > 0 && step % o.eval_every == 0) || step == o.steps) {
      try {
        std::tie(val_total, val_plan) = validation(step);
      } catch (const std::exception& e) {
        return fail(std::string("validation: ") + e.what());
      }
      if (val_total >= 0) sum.val_total = val_total;
      if (!quiet && val_total >= 0)
        std::fprintf(stderr, "[train] step %d val total %.4f plan_l1 %.4f (%zu samples)\n", step,
                     val_total, val_plan, val.size());
    }
    const double epoch = double(step) * o.batch_size * world / double(data.size());
    if (log) log->row(step, epoch, lr, values, gnorm, sps * world, val_total, val_plan);
    sum.last = values;
    sum.step = step;
    for (const auto& kv : values) window_sum[kv.first] += kv.second;
    ++window_steps;

    if (!quiet && (step % std::max(1, o.log_every) == 0 || step == o.steps)) {
      std::ostringstream s;
      s.setf(std::ios::fixed);
      s.precision(4);
      s << "[train] step " << step << "/" << o.steps << " ep ";
      s.precision(2);
      s << epoch << (plan_losses ? "" : " stage1") << " | mean of " << window_steps << ": total ";
      s.precision(4);
      s << window_sum["total"] / window_steps;
      for (const auto& t : trainee->terms()) {
        auto it = window_sum.find(t);
        if (it != window_sum.end()) s << " " << t << " " << it->second / window_steps;
      }
      s.unsetf(std::ios::fixed);
      s.precision(3);
      s << " | lr " << lr << " gnorm " << gnorm << " | " << sps * world << " samples/s";
      if (world > 1) s << " (" << world << " ranks)";
      s << " | ETA " << hms(busy_secs / std::max(1, step - sum.start_step) * (o.steps - step));
      std::cerr << s.str() << "\n";
      window_samples = 0;
      window_steps = 0;
      window_secs = 0;
      window_sum.clear();
    }
    if (o.checkpoint_minutes > 0 && seconds(last_ckpt, Clock::now()) >= 60 * o.checkpoint_minutes) {
      checkpoint(step);
      last_ckpt = Clock::now();
    }
  }
  checkpoint(step);
  sum.finished = step >= o.steps;
  sum.seconds = seconds(t_start, Clock::now());
  sum.samples_per_s = busy_secs > 0 ? double(done_samples) * world / busy_secs : 0;
  if (!quiet) {
    std::cerr << "train: " << (sum.finished ? "finished" : "stopped (" + stop_reason + ")")
              << " at step " << step << "/" << o.steps << "; " << o.out << " and " << sidecar
              << " written";
    if (!sum.finished) std::cerr << "; continue with resume";
    std::cerr << "\n";
  }
  return 0;
}

}  // namespace invd
