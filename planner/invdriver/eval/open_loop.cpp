#include "planner/invdriver/eval/open_loop.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "planner/baselines.h"
#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/eval/agent_removal_probe.h"
#include "planner/invdriver/eval/image_swap_probe.h"
#include "planner/invdriver/eval/lead_detection.h"
#include "planner/invdriver/model/perception_noise.h"
#include "planner/invdriver/runtime.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/dataset_index.h"
#include "planner/invdriver/train/dense_metrics.h"
#include "planner/invdriver/train/previous_keyframe.h"

namespace invd {
namespace fs = std::filesystem;

namespace {

// One planner's evaluators: over every sample, and per navigation command (right, left,
// straight): turns are where the learned planners fail in closed loop, and the split is mostly
// straight; and with a lead vehicle, split by whether the expert slows for it (braking leads are
// the other closed-loop failure).
struct PlannerFigures {
  explicit PlannerFigures(const OpenLoopOptions& o)
      : all(o), by_command(3, OpenLoopEvaluator(o)), lead_slows(o), lead_keeps(o) {}
  void add(const DatasetSample& s, const OpenLoopPrediction& p) {
    all.add(s, p);
    by_command[size_t(s.command)].add(s, p);
    if (expertSlowsForLead(s))
      lead_slows.add(s, p);
    else if (leadVehicle(s) >= 0)
      lead_keeps.add(s, p);
  }
  OpenLoopEvaluator all;
  std::vector<OpenLoopEvaluator> by_command;
  OpenLoopEvaluator lead_slows, lead_keeps;
};

OpenLoopPrediction constantVelocity(ConstantVelocityPlanner& planner, const DatasetSample& s) {
  Observation obs;
  obs.time = s.time;
  obs.speed = s.speed;
  obs.accel = s.accel;
  obs.yaw_rate = s.yaw_rate;
  obs.command = s.command;
  OpenLoopPrediction p;
  p.plan = planner.plan(obs).best().points;
  p.plan_modes = {p.plan};
  return p;
}

std::vector<OpenLoopPrediction> egoMlpPredictions(EgoMlp& mlp, const std::vector<SampleRef>& refs,
                                                  const InvDriverConfig& cfg) {
  const Batch batch = makeBatch(refs, cfg, /*with_images=*/false);
  const auto plan =
      mlp->forward(batch.input.ego_status, batch.input.command, batch.input.target).contiguous();
  auto a = plan.accessor<float, 3>();
  std::vector<OpenLoopPrediction> out(refs.size());
  for (size_t j = 0; j < refs.size(); ++j) {
    for (int64_t t = 0; t < plan.size(1); ++t)
      out[j].plan.emplace_back(a[int64_t(j)][t][0], a[int64_t(j)][t][1]);
    out[j].plan_modes = {out[j].plan};
  }
  return out;
}

// The dense heads' agents, one prediction per sample: the centre heatmap's peaks
// (decodeCentres), every class as car, for the class-agnostic detection AP.
std::vector<OpenLoopPrediction> heatmapPredictions(const BevHeadsOutput& dense,
                                                   const InvDriverConfig& cfg) {
  const BevGrid g = modelBevGrid(cfg);
  const auto heat = torch::sigmoid(dense.heatmap).cpu().contiguous();       // (B, 1, H, W)
  const auto boxes = dense.boxes.cpu().permute({0, 2, 3, 1}).contiguous();  // (B, H, W, code)
  const size_t cells = size_t(g.width) * size_t(g.height);
  std::vector<OpenLoopPrediction> out(size_t(heat.size(0)));
  for (size_t b = 0; b < out.size(); ++b) {
    const float* h = heat[int64_t(b)].data_ptr<float>();
    const float* bx = boxes[int64_t(b)].data_ptr<float>();
    OpenLoopPrediction& p = out[b];
    p.perception = true;
    for (const BevCentre& c : decodeCentres(std::vector<float>(h, h + cells),
                                            std::vector<float>(bx, bx + cells * kBevBoxCode), g)) {
      Agent a;
      a.box = c.box;
      a.velocity = c.velocity;
      a.speed = c.velocity.norm();
      p.agents.push_back(a);
      p.agent_scores.push_back(c.score);
    }
  }
  return out;
}

// The samples drawn: `count` spread evenly, each in the middle of its slice.
std::vector<size_t> drawnSamples(size_t samples, int count) {
  std::vector<size_t> at;
  for (int k = 0; k < count && samples > 0; ++k)
    at.push_back(size_t(k) * samples / size_t(std::max(1, count)) +
                 samples / size_t(2 * std::max(1, count)));
  return at;
}

}  // namespace

int evaluate(const EvalOptions& o) {
  auto fail = [](const std::string& m) {
    std::cerr << "evaluate: " << m << "\n";
    return 1;
  };
  if (o.out_dir.empty()) return fail("no output folder");
  torch::set_num_threads(std::max(1, o.threads));
  retainFreedMemory();
  ShardDataset data(o.data_dir, /*preload=*/false);
  if (data.size() == 0) return fail("no samples under " + o.data_dir + "/shards");
  const std::vector<size_t> idx =
      data.evenSubset(o.max_samples > 0 ? size_t(o.max_samples) : data.size());
  fs::create_directories(o.out_dir);

  InvDriverConfig cfg;
  InvDriverModel model{nullptr};
  EgoMlp mlp{nullptr};
  try {
    if (!o.weights.empty()) {
      cfg = readCheckpointConfig(o.weights);
      model = InvDriverModel(cfg);
      loadCheckpoint(o.weights, model);
      model->eval();
    }
    if (!o.ego_mlp_weights.empty()) {
      mlp = loadEgoMlp(o.ego_mlp_weights);
      mlp->eval();
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  PlannerFigures ev_model(o.metrics), ev_cv(o.metrics), ev_mlp(o.metrics);
  ConstantVelocityPlanner cv_planner;
  const std::vector<size_t> draw_at = drawnSamples(idx.size(), o.bev_images);
  double model_secs = 0;
  ImageSwapProbe probe;       // camera perception: does the plan read the images?
  AgentRemovalProbe removal;  // ground-truth perception: does it read the lead vehicle?
  const bool gt = model && groundTruthPerception(cfg);
  // The dense heads (a trunk: no decoders, no plan): raster IoU, depth and heatmap detections.
  const bool dense = model && cfg.bev_heads, planned = model && !cfg.trunk_only;
  std::map<std::string, double> dense_counts;
  OpenLoopEvaluator ev_heatmap(o.metrics);
  LeadDetection lead_model, lead_heatmap;  // camera perception: is the lead vehicle seen?
  std::vector<std::string> keys;           // per sample, for open_loop_samples.json
  const size_t bs = size_t(std::max(1, o.batch_size));
  const auto t_start = std::chrono::steady_clock::now();
  try {
    for (size_t i = 0; i < idx.size(); i += bs) {
      std::vector<SampleHandle> handles;
      std::vector<SampleRef> refs;
      for (size_t j = i; j < std::min(idx.size(), i + bs); ++j) {
        handles.push_back(data.get(idx[j]));
        refs.push_back(handles.back().ref());
      }
      std::vector<OpenLoopPrediction> inv(refs.size()), mlp_p(refs.size()), heat(refs.size());
      torch::NoGradGuard no_grad;
      if (model) {
        Batch batch = makeBatch(refs, cfg, !gt);
        // The previous keyframe's features (closed loop keeps them from the last tick: untimed).
        if (cfg.temporal_bev) addComputedPreviousBev(model, previousKeyframes(refs), &batch.input);
        const auto t0 = std::chrono::steady_clock::now();
        const ModelOutput out = model->forward(batch.input);
        model_secs += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (planned) inv = decodePredictions(out, batch.input.command, cfg);
        if (refs.size() > 1 && !gt && planned) {
          std::vector<bool> braking_lead;
          for (const SampleRef& ref : refs) braking_lead.push_back(expertSlowsForLead(*ref.second));
          probe.add(out, model, batch.input, cfg, braking_lead);
        }
        if (dense) {
          addCounts(denseCounts(out, batch.targets, cfg), &dense_counts);
          heat = heatmapPredictions(out.dense, cfg);
        }
        for (const SampleRef& ref : refs) {
          if (!gt) break;
          const uint64_t key = noiseKey(ref.first->scenario, ref.first->seed, ref.second->time);
          removal.add(*ref.second, [&](const DatasetSample& scene) {
            const auto plan = model->forward(groundTruthInput(scene, cfg, key)).plan_chosen[0];
            std::vector<Vec2> pts;
            for (int64_t t = 0; t < plan.size(0); ++t)
              pts.emplace_back(plan[t][0].item<double>(), plan[t][1].item<double>());
            return pts;
          });
        }
      }
      if (mlp) mlp_p = egoMlpPredictions(mlp, refs, cfg);
      for (size_t j = 0; j < refs.size(); ++j) {
        const DatasetSample& s = *refs[j].second;
        const OpenLoopPrediction cvp = constantVelocity(cv_planner, s);
        ev_cv.add(s, cvp);
        if (planned) ev_model.add(s, inv[j]);
        char key[160];
        std::snprintf(key, sizeof key, "%s %d %.2f", refs[j].first->scenario.c_str(),
                      refs[j].first->seed, s.time);
        keys.emplace_back(key);
        if (planned && !gt) lead_model.add(s, inv[j]);
        if (dense) ev_heatmap.add(s, heat[j]);
        if (dense) lead_heatmap.add(s, heat[j]);
        if (mlp) ev_mlp.add(s, mlp_p[j]);
        const auto drawn = std::find(draw_at.begin(), draw_at.end(), i + j);
        if (drawn == draw_at.end()) continue;
        const OpenLoopPrediction& shown = planned ? inv[j] : dense ? heat[j] : mlp ? mlp_p[j] : cvp;
        char name[64];
        std::snprintf(name, sizeof name, "bev_%02zu.png", size_t(drawn - draw_at.begin()));
        char title[160];
        std::snprintf(title, sizeof title, "%s  %s s%d  t=%.1f s, command %s",
                      model ? "invdriver"
                      : mlp ? "ego-mlp"
                            : "constant-velocity",
                      refs[j].first->scenario.c_str(), refs[j].first->seed, s.time,
                      toString(s.command));
        drawOpenLoopBev(s, shown, title, (fs::path(o.out_dir) / name).string());
      }
      const size_t done = std::min(idx.size(), i + bs);
      if (done % 200 < bs || done == idx.size())
        std::cerr << "[eval] " << done << "/" << idx.size() << " samples\n";
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  OpenLoopReport r;
  r.split = o.data_dir;
  r.samples = idx.size();
  r.weights = o.weights;
  r.ego_mlp_weights = o.ego_mlp_weights;
  if (planned) r.planners.emplace_back("invdriver", ev_model.all.result());
  r.planners.emplace_back("constant-velocity", ev_cv.all.result());
  if (mlp) r.planners.emplace_back("ego-mlp", ev_mlp.all.result());
  for (const Command c : {Command::left, Command::right, Command::straight}) {
    const std::string tag = std::string(", ") + toString(c);
    if (planned)
      r.by_command.emplace_back("invdriver" + tag, ev_model.by_command[size_t(c)].result());
    r.by_command.emplace_back("constant-velocity" + tag, ev_cv.by_command[size_t(c)].result());
    if (mlp) r.by_command.emplace_back("ego-mlp" + tag, ev_mlp.by_command[size_t(c)].result());
  }
  for (const bool slows : {true, false}) {
    const std::string tag = slows ? ", lead, expert slows" : ", lead, expert does not slow";
    auto pick = [&](PlannerFigures& f) { return (slows ? f.lead_slows : f.lead_keeps).result(); };
    if (planned) r.by_situation.emplace_back("invdriver" + tag, pick(ev_model));
    r.by_situation.emplace_back("constant-velocity" + tag, pick(ev_cv));
    if (mlp) r.by_situation.emplace_back("ego-mlp" + tag, pick(ev_mlp));
  }
  r.invdriver = bool(model);
  if (planned)
    r.per_sample = {{"split", o.data_dir}, {"keys", keys}, {"figures", ev_model.all.samplesJson()}};
  if (dense) {
    r.dense = nlohmann::json(denseMetrics(dense_counts));
    r.dense["samples"] = idx.size();
    r.dense["heatmap_det_ap_agnostic"] = ev_heatmap.result()["det_ap_agnostic"];
  }
  r.model_seconds = model_secs;
  r.image_swap = probe.result();
  r.agent_removal = removal.result();
  r.lead_detection = {{"invdriver", lead_model.result()}, {"heatmap", lead_heatmap.result()}};
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  writeOpenLoopReport(r, o.out_dir);
  std::cerr << "evaluate: wrote " << (fs::path(o.out_dir) / "open_loop.json").string() << " and "
            << "open_loop.md\n";
  return 0;
}

}  // namespace invd
