#include "planner/invdriver/train/trainee.h"

#include <iostream>
#include <list>
#include <set>

#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/dense_metrics.h"

namespace invd {
using nlohmann::json;

namespace {

class InvDriverTrainee : public Trainee {
 public:
  explicit InvDriverTrainee(const InvDriverConfig& c) : model_(c) {}
  torch::nn::Module& module() override { return *model_; }
  std::string kind() const override { return "invdriver"; }
  std::vector<std::string> terms() const override {
    const InvDriverConfig& c = model_->config();
    std::vector<std::string> t;
    if (!c.trunk_only) {
      t = {"motion_reg",     "motion_cls",    "plan_l1",
           "plan_collision", "plan_boundary", "plan_direction"};
      if (!groundTruthPerception(c))
        t.insert(t.begin(), {"map_cls", "map_pts", "map_dir", "det_cls", "det_box"});
      if (c.loss.plan_clearance > 0) t.push_back("plan_clearance");
    }
    for (const auto& [name, weight] : {std::pair<const char*, double>{"depth", c.loss.depth},
                                       {"bev_raster", c.loss.bev_raster},
                                       {"bev_centre", c.loss.bev_centre},
                                       {"bev_box", c.loss.bev_box}})
      if (weight > 0) t.push_back(name);
    return t;
  }
  bool needsImages() const override { return !groundTruthPerception(model_->config()); }
  LossTerms losses(const Batch& b, bool plan_losses) override {
    const ModelOutput out = model_->forward(b.input);
    LossTerms t = computeLosses(out, b.targets, model_->config(), plan_losses);
    if (!plan_losses && !model_->config().trunk_only) {
      // computeLosses keeps plan_l1 without the constraints; VAD's first stage trains no
      // planning term at all, so the total leaves every plan_* term out (they are still logged).
      auto total = torch::zeros({}, out.plan.options());
      for (const auto& kv : t)
        if (kv.first != "total" && kv.first.rfind("plan_", 0) != 0) total = total + kv.second;
      t["total"] = total;
    }
    return t;
  }
  LossTerms validationLosses(const Batch& b, std::map<std::string, double>* counts) override {
    const ModelOutput out = model_->forward(b.input);
    if (counts) addCounts(denseCounts(out, b.targets, model_->config()), counts);
    return computeLosses(out, b.targets, model_->config(), true);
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

}  // namespace

std::unique_ptr<Trainee> makeInvDriverTrainee(const InvDriverConfig& config) {
  return std::make_unique<InvDriverTrainee>(config);
}

std::unique_ptr<Trainee> makeEgoMlpTrainee(const EgoMlpConfig& config) {
  return std::make_unique<EgoMlpTrainee>(config);
}

namespace {

// The archive's tensor at a dotted name (through its nested archives); undefined if absent.
torch::Tensor readNested(torch::serialize::InputArchive& root, const std::string& name,
                         bool buffer) {
  std::list<torch::serialize::InputArchive> chain;  // stable addresses as it grows
  torch::serialize::InputArchive* at = &root;
  size_t start = 0;
  for (size_t dot = name.find('.'); dot != std::string::npos; dot = name.find('.', start)) {
    chain.emplace_back();
    if (!at->try_read(name.substr(start, dot - start), chain.back())) return {};
    at = &chain.back();
    start = dot + 1;
  }
  torch::Tensor t;
  if (!at->try_read(name.substr(start), t, buffer)) return {};
  return t;
}

}  // namespace

PartsTaken initFromParts(torch::nn::Module& module, const std::vector<std::string>& paths) {
  torch::NoGradGuard no_grad;
  PartsTaken taken;
  std::set<std::string> loaded;
  for (const std::string& path : paths) {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    size_t n = 0;
    auto take = [&](const std::string& name, torch::Tensor& dst, bool buffer) {
      const torch::Tensor src = readNested(archive, name, buffer);
      if (!src.defined()) return;
      if (src.sizes() != dst.sizes()) {
        taken.reshaped.push_back(path + ": " + name);
        return;
      }
      dst.copy_(src);
      loaded.insert(name);
      ++n;
    };
    for (auto& p : module.named_parameters(true)) take(p.key(), p.value(), false);
    for (auto& b : module.named_buffers(true)) take(b.key(), b.value(), true);
    taken.counts.push_back(n);
  }
  for (auto& p : module.named_parameters(true))
    if (!loaded.count(p.key())) taken.fresh.push_back(p.key());
  return taken;
}

std::string loadStartingWeights(Trainee& trainee, const std::string& init_from,
                                const std::vector<std::string>& init_parts,
                                const std::string& prior_from, bool quiet) {
  if (!init_from.empty() && !init_parts.empty())
    return "start from one checkpoint (init_from) or from parts (init_parts), not both";
  if (!init_parts.empty()) {
    PartsTaken taken;
    try {
      taken = initFromParts(trainee.module(), init_parts);
    } catch (const std::exception& e) {
      return std::string("cannot start from the parts: ") + e.what();
    }
    if (!quiet) {
      for (size_t i = 0; i < init_parts.size(); ++i)
        std::cerr << "train: " << taken.counts[i] << " tensors from " << init_parts[i] << "\n";
      std::cerr << "train: " << taken.fresh.size() << " parameters are new (in none):";
      for (const auto& name : taken.fresh) std::cerr << " " << name;
      std::cerr << "\n";
      for (const auto& name : taken.reshaped)
        std::cerr << "train: not taken, another shape: " << name << "\n";
    }
  }
  if (!init_from.empty()) {
    std::vector<std::string> fresh;
    try {
      fresh = trainee.initFrom(init_from);
    } catch (const std::exception& e) {
      return "cannot start from " + init_from + ": " + e.what();
    }
    if (!quiet) {
      std::cerr << "train: starting from the weights of " << init_from << "\n";
      if (!fresh.empty()) {
        std::cerr << "train: " << fresh.size() << " tensors are new (not in it):";
        for (const auto& name : fresh) std::cerr << " " << name;
        std::cerr << "\n";
      }
    }
  }
  if (!prior_from.empty()) {
    try {
      trainee.initPrior(prior_from);
    } catch (const std::exception& e) {
      return "cannot load the plan prior from " + prior_from + ": " + e.what();
    }
    if (!quiet) std::cerr << "train: plan prior from " << prior_from << "\n";
  }
  return "";
}

}  // namespace invd
