#include "planner/invdriver/train.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <unordered_map>

#include "planner/invdriver/batch.h"
#include "planner/invdriver/dataset_index.h"
#include "planner/invdriver/losses.h"
#include "planner/invdriver/model.h"
#include "planner/invdriver/oversampling.h"
#include "planner/invdriver/runtime.h"
#include "sim/world/atomic_file.h"

namespace invd {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

namespace {

constexpr int kStateVersion = 1;
constexpr double kPi = 3.14159265358979323846;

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

// What train() needs from a model: its module, loss terms and final checkpoint format.
class Trainee {
 public:
  virtual ~Trainee() = default;
  virtual torch::nn::Module& module() = 0;
  virtual std::string kind() const = 0;
  virtual std::vector<std::string> terms() const = 0;  // without "total"
  virtual bool needsImages() const = 0;
  virtual LossTerms losses(const Batch& b, bool plan_losses) = 0;
  virtual void save(const std::string& path) = 0;
  // Loads the weights of a checkpoint of the same architecture (resume).
  virtual void load(const std::string& path) = 0;
  // Starts from a checkpoint's weights (fine-tuning); returns the parameters it did not have.
  virtual std::vector<std::string> initFrom(const std::string& path) {
    load(path);
    return {};
  }
  // Loads a trained ego-MLP into the model's plan prior (InVDriver with plan_prior only).
  virtual void initPrior(const std::string&) {
    throw std::runtime_error("only an InVDriver with plan_prior has a plan prior");
  }
  virtual json config() const = 0;
  // Empty if a sidecar with this config can be resumed; otherwise why not.
  virtual std::string incompatibility(const json& config) const = 0;
};

class InvDriverTrainee : public Trainee {
 public:
  explicit InvDriverTrainee(const InvDriverConfig& c) : model_(c) {}
  torch::nn::Module& module() override { return *model_; }
  std::string kind() const override { return "invdriver"; }
  std::vector<std::string> terms() const override {
    return {"map_cls",        "map_pts",       "map_dir",       "det_cls",
            "det_box",        "motion_reg",    "motion_cls",    "plan_l1",
            "plan_collision", "plan_boundary", "plan_direction"};
  }
  bool needsImages() const override { return true; }
  LossTerms losses(const Batch& b, bool plan_losses) override {
    const ModelOutput out = model_->forward(b.input);
    LossTerms t = computeLosses(out, b.targets, model_->config(), plan_losses);
    if (!plan_losses) {
      // computeLosses keeps plan_l1 without the constraints; VAD's first stage trains no
      // planning term at all, so the total leaves every plan_* term out (they are still logged).
      auto total = torch::zeros({}, out.plan.options());
      for (const auto& kv : t)
        if (kv.first != "total" && kv.first.rfind("plan_", 0) != 0) total = total + kv.second;
      t["total"] = total;
    }
    return t;
  }
  void save(const std::string& path) override { saveCheckpoint(path, model_); }
  void load(const std::string& path) override { loadCheckpoint(path, model_); }
  std::vector<std::string> initFrom(const std::string& path) override {
    return initFromCheckpoint(path, model_);
  }
  void initPrior(const std::string& path) override { initPlanPrior(path, model_); }
  json config() const override { return toJson(model_->config()); }
  std::string incompatibility(const json& config) const override {
    std::string why;
    for (const auto& d : architectureMismatches(fromJson(config), model_->config()))
      why += "\n  " + d;
    return why;
  }

 private:
  InvDriverModel model_;
};

class EgoMlpTrainee : public Trainee {
 public:
  explicit EgoMlpTrainee(const EgoMlpConfig& c) : model_(c) {}
  torch::nn::Module& module() override { return *model_; }
  std::string kind() const override { return "ego-mlp"; }
  std::vector<std::string> terms() const override { return {"plan_l1"}; }
  bool needsImages() const override { return false; }
  LossTerms losses(const Batch& b, bool) override {
    return egoMlpLoss(model_->forward(b.input.ego_status, b.input.command, b.input.target),
                      b.targets);
  }
  void save(const std::string& path) override { saveEgoMlp(path, model_); }
  void load(const std::string& path) override {
    EgoMlp loaded = loadEgoMlp(path);
    torch::NoGradGuard no_grad;
    auto dst = model_->named_parameters();
    for (const auto& kv : loaded->named_parameters()) dst[kv.key()].copy_(kv.value());
  }
  json config() const override { return toJson(model_->config()); }
  std::string incompatibility(const json& config) const override {
    return config == toJson(model_->config()) ? "" : "\n  ego-MLP config differs";
  }

 private:
  EgoMlp model_;
};

torch::Tensor rngState() {
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  return gen.get_state();
}

void setRngState(const torch::Tensor& state) {
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  gen.set_state(state);
}

// Checkpoints and their sidecars are replaced atomically (sim/world/atomic_file.h).
template <typename Write>
void atomicWrite(const std::string& path, Write write) {
  replaceFileAtomically(path, write);
}

// The CSV log: one row per step; a resumed run drops rows after its checkpoint.
class LossLog {
 public:
  LossLog(const std::string& path, const std::vector<std::string>& terms, int resume_step)
      : path_(path), terms_(terms) {
    header_ = "step,epoch,lr,total";
    for (const auto& t : terms_) header_ += "," + t;
    header_ += ",grad_norm,samples_per_s,val_total,val_plan_l1";
    std::vector<std::string> keep;
    if (resume_step > 0) {
      std::ifstream in(path_);
      std::string line;
      bool first = true;
      while (std::getline(in, line)) {
        if (first) {
          first = false;
          if (line != header_) break;  // another format: start afresh
          continue;
        }
        if (!line.empty() && std::stol(line.substr(0, line.find(','))) <= resume_step)
          keep.push_back(line);
      }
    }
    out_.open(path_, std::ios::trunc);
    out_ << header_ << "\n";
    for (const auto& l : keep) out_ << l << "\n";
    out_.flush();
  }

  void row(int step, double epoch, double lr, const std::map<std::string, double>& v,
           double grad_norm, double sps, double val_total, double val_plan) {
    std::ostringstream s;
    s.precision(9);
    s << step << "," << epoch << "," << lr << "," << v.at("total");
    for (const auto& t : terms_) {
      s << ",";
      auto it = v.find(t);
      if (it != v.end()) s << it->second;
    }
    s << "," << grad_norm << "," << sps << ",";
    if (val_total >= 0) s << val_total;
    s << ",";
    if (val_plan >= 0) s << val_plan;
    out_ << s.str() << "\n";
    out_.flush();
  }

 private:
  std::string path_, header_;
  std::vector<std::string> terms_;
  std::ofstream out_;
};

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
  double lr = floor + (o.lr - floor) * 0.5 * (1 + std::cos(kPi * progress));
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
  if (o.batch_size <= 0 || o.steps <= 0) return fail("batch_size and steps must be positive");
  torch::set_num_threads(std::max(1, o.threads));
  retainFreedMemory();  // reuse freed activations instead of page-faulting fresh ones every step

  // Model first, from the seed: a fresh run and a resumed one build it identically.
  torch::manual_seed(o.seed);
  std::unique_ptr<Trainee> trainee;
  InvDriverConfig batch_cfg = o.model;
  try {
    if (o.ego_mlp) {
      trainee = std::make_unique<EgoMlpTrainee>(o.ego_mlp_config);
      batch_cfg.plan_points = o.ego_mlp_config.future_steps;
    } else {
      trainee = std::make_unique<InvDriverTrainee>(o.model);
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
  if (o.oversampling.active() && !o.quiet)
    std::cerr << "train: oversampling " << pool.turn_samples << " turn samples x"
              << o.oversampling.turns << ", " << pool.braking_samples << " braking samples x"
              << o.oversampling.braking << ": " << epoch_size << " draws per epoch from "
              << data.size() << " samples\n";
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

  auto state_json = [&](int step, double train_seconds) {
    return json{{"version", kStateVersion},
                {"kind", trainee->kind()},
                {"step", step},
                {"steps", o.steps},
                {"seed", o.seed},
                {"batch_size", o.batch_size},
                {"train_samples", data.size()},
                {"epoch_size", epoch_size},
                {"lr", o.lr},
                {"stage1_steps", o.stage1_steps},
                {"train_seconds", train_seconds},
                {"config_path", o.config_path},
                {"init_from", o.init_from},
                {"prior_from", o.prior_from},
                {"config", trainee->config()}};
  };

  // Resume.
  int step = 0;
  double prior_seconds = 0;
  if (o.resume && fs::exists(sidecar)) {
    try {
      torch::serialize::InputArchive top, m, opt;
      top.load_from(sidecar);
      c10::IValue v;
      top.read("state", v);
      const json st = json::parse(v.toStringRef());
      if (st.at("version") != kStateVersion || st.at("kind") != trainee->kind())
        return fail(sidecar + " is a " + st.value("kind", std::string("?")) +
                    " state of another version or kind");
      const std::string why = trainee->incompatibility(st.at("config"));
      if (!why.empty()) return fail(sidecar + " was trained with another architecture:" + why);
      if (st.at("seed") != o.seed || st.at("batch_size") != o.batch_size ||
          st.at("train_samples") != data.size() ||
          st.value("epoch_size", data.size()) != epoch_size)
        return fail(sidecar + " was trained with another seed, batch size or training set (" +
                    st.dump() + "); resuming would not continue the same run");
      if (st.at("steps") != o.steps)
        std::cerr << "train: warning: resuming a " << st.at("steps")
                  << "-step run with steps = " << o.steps << " (the schedule changes)\n";
      top.read("model", m);
      module.load(m);
      top.read("optimizer", opt);
      optimizer.load(opt);
      top.read("rng", v);
      setRngState(v.toTensor());
      step = st.at("step");
      prior_seconds = st.value("train_seconds", 0.0);
      if (!o.quiet) std::cerr << "train: resumed " << sidecar << " at step " << step << "\n";
    } catch (const std::exception& e) {
      return fail("cannot resume from " + sidecar + ": " + e.what());
    }
  } else if (o.resume) {
    std::cerr << "train: no resume state at " << sidecar << "; starting from step 0\n";
  }
  if (step == 0 && !o.init_from.empty()) {
    std::vector<std::string> fresh;
    try {
      fresh = trainee->initFrom(o.init_from);
    } catch (const std::exception& e) {
      return fail("cannot start from " + o.init_from + ": " + e.what());
    }
    if (!o.quiet) {
      std::cerr << "train: starting from the weights of " << o.init_from << "\n";
      if (!fresh.empty()) {
        std::cerr << "train: " << fresh.size() << " tensors are new (not in it):";
        for (const auto& name : fresh) std::cerr << " " << name;
        std::cerr << "\n";
      }
    }
  }
  if (step == 0 && !o.prior_from.empty()) {
    try {
      trainee->initPrior(o.prior_from);
    } catch (const std::exception& e) {
      return fail("cannot load the plan prior from " + o.prior_from + ": " + e.what());
    }
    if (!o.quiet) std::cerr << "train: plan prior from " << o.prior_from << "\n";
  }
  sum.start_step = step;
  sum.step = step;
  LossLog log(csv, trainee->terms(), step);

  auto checkpoint = [&](int at) {
    const double secs = prior_seconds + seconds(t_start, Clock::now());
    atomicWrite(o.out, [&](const std::string& p) { trainee->save(p); });
    atomicWrite(sidecar, [&](const std::string& p) {
      torch::serialize::OutputArchive top, m, opt;
      module.save(m);
      optimizer.save(opt);
      top.write("model", m);
      top.write("optimizer", opt);
      top.write("rng", rngState());
      top.write("state", c10::IValue(state_json(at, secs).dump()));
      top.save_to(p);
    });
    plotLossCsv(csv, png);
  };

  auto validation = [&]() -> std::pair<double, double> {
    if (val.empty()) return {-1, -1};
    torch::NoGradGuard no_grad;
    module.eval();
    double total = 0, plan = 0;
    size_t n = 0;
    for (size_t i = 0; i < val.size(); i += size_t(o.batch_size)) {
      std::vector<SampleRef> refs;
      for (size_t j = i; j < std::min(val.size(), i + size_t(o.batch_size)); ++j)
        refs.emplace_back(val[j].get(), &val[j]->samples[0]);
      const LossTerms t = trainee->losses(makeBatch(refs, batch_cfg, trainee->needsImages()), true);
      total += t.at("total").item<double>() * double(refs.size());
      plan += t.at("plan_l1").item<double>() * double(refs.size());
      n += refs.size();
    }
    module.train();
    return {total / double(n), plan / double(n)};
  };

  // The epoch orders in use (a batch may straddle two epochs).
  std::unordered_map<uint64_t, std::vector<size_t>> orders;
  auto sampleAt = [&](uint64_t k) {
    const uint64_t epoch = k / epoch_size;
    auto it = orders.find(epoch);
    if (it == orders.end()) {
      if (orders.size() >= 2) orders.clear();
      it = orders
               .emplace(epoch, o.oversampling.active() ? shuffledPool(pool.indices, o.seed, epoch)
                                                       : data.epochOrder(o.seed, epoch))
               .first;
    }
    return data.get(it->second[size_t(k % epoch_size)]);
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
    if (o.stop_after_steps >= 0 && step >= o.stop_after_steps) {
      stop_reason = "stop_after_steps";
      break;
    }
    if (o.time_budget_minutes > 0 && seconds(t_start, Clock::now()) >= 60 * o.time_budget_minutes) {
      stop_reason = "time budget";
      break;
    }
    const auto t0 = Clock::now();
    const double lr = learningRate(o, step);
    for (auto& g : optimizer.param_groups())
      static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr);
    std::vector<SampleHandle> handles;
    std::vector<SampleRef> refs;
    for (int j = 0; j < o.batch_size; ++j) {
      handles.push_back(sampleAt(uint64_t(step) * uint64_t(o.batch_size) + uint64_t(j)));
      refs.push_back(handles.back().ref());
    }
    const bool plan_losses = step >= o.stage1_steps;
    LossTerms terms;
    try {
      terms = trainee->losses(makeBatch(refs, batch_cfg, trainee->needsImages()), plan_losses);
    } catch (const std::exception& e) {
      return fail("step " + std::to_string(step + 1) + ": " + e.what());
    }
    std::map<std::string, double> values;
    for (const auto& kv : terms) values[kv.first] = kv.second.item<double>();
    if (!std::isfinite(values["total"])) {
      std::cerr << "train: stopping: the loss is not finite at step " << step + 1 << " (";
      for (const auto& kv : values) std::cerr << " " << kv.first << "=" << kv.second;
      std::cerr << " ); nothing saved, the last checkpoint (" << o.out << ") is kept\n";
      return 2;
    }
    optimizer.zero_grad();
    terms.at("total").backward();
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
        std::tie(val_total, val_plan) = validation();
      } catch (const std::exception& e) {
        return fail(std::string("validation: ") + e.what());
      }
      if (val_total >= 0) sum.val_total = val_total;
      if (!o.quiet && val_total >= 0)
        std::fprintf(stderr, "[train] step %d val total %.4f plan_l1 %.4f (%zu samples)\n", step,
                     val_total, val_plan, val.size());
    }
    const double epoch = double(step) * o.batch_size / double(data.size());
    log.row(step, epoch, lr, values, gnorm, sps, val_total, val_plan);
    sum.last = values;
    sum.step = step;
    for (const auto& kv : values) window_sum[kv.first] += kv.second;
    ++window_steps;

    if (!o.quiet && (step % std::max(1, o.log_every) == 0 || step == o.steps)) {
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
      s << " | lr " << lr << " gnorm " << gnorm << " | " << sps << " samples/s | ETA "
        << hms(busy_secs / std::max(1, step - sum.start_step) * (o.steps - step));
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
  sum.samples_per_s = busy_secs > 0 ? done_samples / busy_secs : 0;
  if (!o.quiet) {
    std::cerr << "train: " << (sum.finished ? "finished" : "stopped (" + stop_reason + ")")
              << " at step " << step << "/" << o.steps << "; " << o.out << " and " << sidecar
              << " written";
    if (!sum.finished) std::cerr << "; continue with resume";
    std::cerr << "\n";
  }
  return 0;
}

// --- the loss plot ------------------------------------------------------------------------------

bool plotLossCsv(const std::string& csv_path, const std::string& png_path) {
  std::ifstream in(csv_path);
  std::string line;
  if (!std::getline(in, line)) return false;
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) names.push_back(c);
  }
  std::vector<std::vector<std::pair<double, double>>> cols(names.size());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (cells.empty()) continue;
    const double x = std::atof(cells[0].c_str());
    for (size_t i = 1; i < cells.size() && i < names.size(); ++i) {
      if (cells[i].empty()) continue;
      const double v = std::atof(cells[i].c_str());
      if (std::isfinite(v) && v > 0) cols[i].emplace_back(x, v);
    }
  }
  struct Series {
    const char* name;
    cv::Scalar colour;  // BGR
    bool smooth, markers;
    const char* label;
  };
  const std::vector<Series> wanted = {{"total", {190, 190, 245}, false, false, "total (raw)"},
                                      {"total", {40, 40, 200}, true, false, nullptr},
                                      {"val_total", {20, 140, 20}, false, true, nullptr},
                                      {"map_pts", {200, 120, 0}, true, false, nullptr},
                                      {"det_box", {160, 0, 160}, true, false, nullptr},
                                      {"motion_reg", {0, 140, 200}, true, false, nullptr},
                                      {"plan_l1", {90, 90, 90}, true, false, nullptr}};
  std::vector<std::pair<const Series*, std::vector<std::pair<double, double>>>> draw;
  double x_max = 1, y_lo = 1e30, y_hi = -1e30;
  for (const auto& s : wanted) {
    const auto it = std::find(names.begin(), names.end(), s.name);
    if (it == names.end()) continue;
    auto pts = cols[size_t(it - names.begin())];
    if (pts.empty()) continue;
    if (s.smooth && pts.size() >= 20) {  // running geometric mean over ~1/50 of the run
      const size_t w = std::max<size_t>(2, pts.size() / 50);
      std::vector<std::pair<double, double>> sm;
      double acc = 0;
      for (size_t i = 0; i < pts.size(); ++i) {
        acc += std::log10(pts[i].second);
        if (i >= w) acc -= std::log10(pts[i - w].second);
        if (i + 1 >= w) sm.emplace_back(pts[i].first, std::pow(10.0, acc / double(w)));
      }
      pts = sm;
    }
    for (const auto& p : pts) {
      x_max = std::max(x_max, p.first);
      y_lo = std::min(y_lo, p.second);
      y_hi = std::max(y_hi, p.second);
    }
    draw.emplace_back(&s, std::move(pts));
  }
  const int w = 960, h = 540, left = 70, right = 150, top = 30, bottom = 50;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  if (draw.empty()) return cv::imwrite(png_path, img);
  double ly0 = std::floor(std::log10(y_lo)), ly1 = std::ceil(std::log10(y_hi));
  if (ly1 <= ly0) ly1 = ly0 + 1;
  auto px = [&](double x) { return left + int((w - left - right) * x / x_max); };
  auto py = [&](double y) {
    return top + int((h - top - bottom) * (ly1 - std::log10(y)) / (ly1 - ly0));
  };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  for (double e = ly0; e <= ly1; e += 1)
    for (double m : {1.0, 2.0, 5.0}) {
      const double y = m * std::pow(10.0, e);
      if (std::log10(y) > ly1 + 1e-9) break;
      const int yy = py(y);
      cv::line(img, {left, yy}, {w - right, yy},
               m == 1 ? cv::Scalar(200, 200, 200) : cv::Scalar(235, 235, 235));
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", y);
      if (m == 1 || ly1 - ly0 <= 2)
        cv::putText(img, buf, {4, yy + 4}, font, 0.4, {60, 60, 60}, 1, cv::LINE_AA);
    }
  for (int i = 0; i <= 5; ++i) {
    const double x = x_max * i / 5;
    const int xx = px(x);
    cv::line(img, {xx, top}, {xx, h - bottom}, {235, 235, 235});
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", x);
    cv::putText(img, buf, {xx - 12, h - bottom + 18}, font, 0.4, {60, 60, 60}, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {w - right, h - bottom}, {120, 120, 120});
  cv::putText(img, "step", {w / 2 - 20, h - 12}, font, 0.5, {60, 60, 60}, 1, cv::LINE_AA);
  cv::putText(img, "loss (log scale)", {left, 20}, font, 0.5, {60, 60, 60}, 1, cv::LINE_AA);
  int legend_y = top + 10;
  for (const auto& [s, pts] : draw) {
    std::vector<cv::Point> poly;
    for (const auto& p : pts) poly.emplace_back(px(p.first), py(p.second));
    cv::polylines(img, poly, false, s->colour, s->markers || !s->smooth ? 1 : 2, cv::LINE_AA);
    if (s->markers)
      for (const auto& q : poly) cv::circle(img, q, 3, s->colour, cv::FILLED, cv::LINE_AA);
    cv::line(img, {w - right + 10, legend_y}, {w - right + 35, legend_y}, s->colour, 2);
    cv::putText(img, s->label ? s->label : s->name, {w - right + 40, legend_y + 4}, font, 0.45,
                {40, 40, 40}, 1, cv::LINE_AA);
    legend_y += 20;
  }
  return cv::imwrite(png_path, img);
}

}  // namespace invd
