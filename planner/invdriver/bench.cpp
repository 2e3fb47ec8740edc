#include "planner/invdriver/bench.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "planner/invdriver/inference.h"
#include "planner/invdriver/model/intra_attention.h"
#include "planner/invdriver/runtime.h"
#include "sim/world/route_ahead.h"

namespace invd {
namespace {

using Clock = std::chrono::steady_clock;

template <typename F>
double meanMs(F&& f, int iterations) {
  f();  // warm-up
  const auto t0 = Clock::now();
  for (int i = 0; i < iterations; ++i) f();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / iterations;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  return v[i];
}

}  // namespace

AttentionBenchResult benchIntraAttention(int groups, int points, int dim, int heads, int threads,
                                         int iterations) {
  retainFreedMemory();
  torch::set_num_threads(std::max(1, threads));
  torch::manual_seed(0);
  IntraAttentionOptions o;
  o.dim = dim;
  o.heads = heads;
  IntraAttention layer(o);
  layer->eval();
  torch::InferenceMode guard;
  auto x = torch::randn({1, int64_t(groups) * points, dim});
  auto pos = torch::randn({1, int64_t(groups) * points, dim});
  AttentionBenchResult r;
  r.groups = groups;
  r.points = points;
  r.dim = dim;
  r.heads = heads;
  r.threads = threads;
  r.iterations = iterations;
  layer->setMode(AttentionMode::grouped);
  auto a = layer(x, points, pos);
  r.grouped_ms = meanMs([&] { layer(x, points, pos); }, iterations);
  layer->setMode(AttentionMode::dense_masked);
  auto b = layer(x, points, pos);
  r.dense_masked_ms = meanMs([&] { layer(x, points, pos); }, iterations);
  layer->setMode(AttentionMode::full);
  r.full_ms = meanMs([&] { layer(x, points, pos); }, iterations);
  r.speedup = r.dense_masked_ms / std::max(r.grouped_ms, 1e-9);
  r.max_abs_diff = (a - b).abs().max().item<double>();
  return r;
}

Observation syntheticObservation(const CameraRig& rig) {
  Observation obs;
  obs.speed = 8;
  // A straight route, as routeAhead gives it, for a model that reads the route ahead.
  for (int i = 1; i <= kRouteAheadPoints; ++i) obs.route.push_back({kRouteAheadSpacing * i, 0.0});
  obs.target = obs.route.back();
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (const Camera& cam : rig.cameras) {
    CameraImage img;
    img.camera = cam.name;
    img.width = cam.width;
    img.height = cam.height;
    img.rgb.resize(size_t(cam.width) * size_t(cam.height) * 3);
    for (auto& v : img.rgb) v = uint8_t(byte(rng));
    obs.images.push_back(std::move(img));
  }
  return obs;
}

namespace {

double maxPlanDifference(const Plan& a, const Plan& b) {
  double diff = a.modes.size() == b.modes.size() ? 0.0 : 1e9;
  for (size_t m = 0; m < a.modes.size() && m < b.modes.size(); ++m)
    for (size_t i = 0; i < a.modes[m].points.size() && i < b.modes[m].points.size(); ++i)
      diff = std::max(diff, (a.modes[m].points[i] - b.modes[m].points[i]).cwiseAbs().maxCoeff());
  return diff;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

// Wall times (ms) of `iterations` runs of `a` and `b`, alternating, each first on every other
// round, so that neither gains from the other's warm caches. `after_a` runs after each `a`.
std::pair<std::vector<double>, std::vector<double>> timeAlternately(
    const std::function<void()>& a, const std::function<void()>& b, int iterations,
    const std::function<void()>& after_a = [] {}) {
  auto timed = [](const std::function<void()>& f) {
    const auto t0 = Clock::now();
    f();
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  std::vector<double> ta, tb;
  for (int i = 0; i < std::max(1, iterations); ++i) {
    if (i % 2) tb.push_back(timed(b));
    ta.push_back(timed(a));
    after_a();
    if (!(i % 2)) tb.push_back(timed(b));
  }
  return {ta, tb};
}

}  // namespace

AttentionTrainingBenchResult benchFullAttentionTraining(int groups, int points, int batch,
                                                        int threads, int iterations) {
  torch::set_num_threads(std::max(1, threads));
  torch::manual_seed(0);
  IntraAttentionOptions o;
  o.mode = AttentionMode::full;
  IntraAttention layer(o);
  layer->train();
  const auto x = torch::randn({batch, int64_t(groups) * points, o.dim}).requires_grad_();
  const auto pos = torch::randn_like(x), weight = torch::randn_like(x);
  auto step = [&](bool own) {
    layer->setFastKernels(own);
    layer->attn->setFastKernels(own);
    layer->zero_grad();
    x.mutable_grad() = torch::Tensor();
    (layer(x, points, pos) * weight).sum().backward();
  };
  auto gradients = [&](bool own) {
    step(own);
    std::vector<torch::Tensor> g{x.grad().clone()};
    for (const auto& p : layer->parameters()) g.push_back(p.grad().clone());
    return g;
  };
  AttentionTrainingBenchResult r;
  r.groups = groups;
  r.points = points;
  r.batch = batch;
  r.threads = threads;
  const auto own = gradients(true), reference = gradients(false);
  for (size_t i = 0; i < own.size(); ++i)
    r.max_grad_diff = std::max(r.max_grad_diff, (own[i] - reference[i]).abs().max().item<double>());
  const auto [ta, tb] = timeAlternately([&] { step(true); }, [&] { step(false); }, iterations);
  r.iterations = int(ta.size());
  r.own_ms = mean(ta);
  r.torch_ms = mean(tb);
  r.speedup = r.torch_ms / std::max(r.own_ms, 1e-9);
  return r;
}

InferenceBenchResult benchInference(const InvDriverConfig& config, int threads, int iterations,
                                    int warmup) {
  const CameraRig rig = CameraRig::nuscenes(config.image_width, config.image_height);
  InvDriverPlannerOptions opts;
  opts.threads = threads;
  InvDriverPlanner planner(config, rig, opts);
  opts.reference_kernels = true;
  InvDriverPlanner reference(config, rig, opts);  // the same seed: the same weights
  const Observation obs = syntheticObservation(rig);
  InferenceBenchResult r;
  for (int i = 0; i < warmup; ++i)
    r.plan_max_abs_diff =
        std::max(r.plan_max_abs_diff, maxPlanDifference(planner.plan(obs), reference.plan(obs)));
  std::vector<double> model, pre;
  const auto [total, ref] =
      timeAlternately([&] { planner.plan(obs); }, [&] { reference.plan(obs); }, iterations,
                      [&] {
                        model.push_back(planner.lastTiming().model_ms);
                        pre.push_back(planner.lastTiming().preprocess_ms);
                      });
  r.threads = threads;
  r.iterations = int(total.size());
  r.parameters = planner.parameterCount();
  r.planner_ms_mean = mean(total);
  r.planner_ms_p50 = percentile(total, 0.5);
  r.planner_ms_p95 = percentile(total, 0.95);
  r.planner_ms_min = *std::min_element(total.begin(), total.end());
  r.model_ms_mean = mean(model);
  r.preprocess_ms_mean = mean(pre);
  std::tie(r.reference_ms_mean, r.reference_ms_p95) = meanAndP95(ref);
  return r;
}

AttentionModeCallResult benchAttentionModes(const InvDriverConfig& config, int threads,
                                            int iterations, int warmup) {
  const CameraRig rig = CameraRig::nuscenes(config.image_width, config.image_height);
  InvDriverPlannerOptions opts;
  opts.threads = threads;
  InvDriverConfig masked = config, unmasked = config;
  masked.attention_mode = AttentionMode::grouped;
  unmasked.attention_mode = AttentionMode::full;
  InvDriverPlanner a(masked, rig, opts), b(unmasked, rig, opts);
  const Observation obs = syntheticObservation(rig);
  AttentionModeCallResult r;
  r.plan_difference = maxPlanDifference(a.plan(obs), b.plan(obs));
  for (int i = 1; i < warmup; ++i) {
    a.plan(obs);
    b.plan(obs);
  }
  const auto [ta, tb] = timeAlternately([&] { a.plan(obs); }, [&] { b.plan(obs); }, iterations);
  r.threads = threads;
  r.iterations = int(ta.size());
  std::tie(r.masked_ms_mean, r.masked_ms_p95) = meanAndP95(ta);
  std::tie(r.unmasked_ms_mean, r.unmasked_ms_p95) = meanAndP95(tb);
  r.speedup = r.unmasked_ms_mean / std::max(r.masked_ms_mean, 1e-9);
  return r;
}

std::vector<RowCallTiming> benchRowCalls(
    const std::vector<std::pair<std::string, InvDriverConfig>>& rows, int threads, int iterations,
    int warmup) {
  std::vector<std::unique_ptr<InvDriverPlanner>> planners;
  std::vector<Observation> observations;
  for (const auto& [name, config] : rows) {
    const CameraRig rig = CameraRig::nuscenes(config.image_width, config.image_height);
    InvDriverPlannerOptions opts;
    opts.threads = threads;
    torch::manual_seed(0);
    planners.push_back(std::make_unique<InvDriverPlanner>(config, rig, opts));
    observations.push_back(syntheticObservation(rig));
  }
  const size_t n = rows.size();
  for (int w = 0; w < std::max(1, warmup); ++w)
    for (size_t i = 0; i < n; ++i) planners[i]->plan(observations[i]);
  std::vector<std::vector<double>> ms(n);
  for (int it = 0; it < std::max(1, iterations); ++it)
    for (size_t k = 0; k < n; ++k) {
      const size_t i = (k + size_t(it)) % n;
      const auto t0 = Clock::now();
      planners[i]->plan(observations[i]);
      ms[i].push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  std::vector<RowCallTiming> out;
  for (size_t i = 0; i < n; ++i) {
    RowCallTiming t;
    t.name = rows[i].first;
    std::tie(t.ms_mean, t.ms_p95) = meanAndP95(ms[i]);
    out.push_back(t);
  }
  return out;
}

BlasCoreBenchResult benchBlasCores(const InvDriverConfig& config, int threads, int iterations,
                                   int warmup) {
  BlasCoreBenchResult r;
  r.core = blasCore();
  r.avx512_core = avx512BlasCore();
  if (r.core.empty() || r.avx512_core.empty() || r.avx512_core == r.core) return r;
  const CameraRig rig = CameraRig::nuscenes(config.image_width, config.image_height);
  InvDriverPlannerOptions opts;
  opts.threads = threads;
  InvDriverPlanner planner(config, rig, opts);
  const Observation obs = syntheticObservation(rig);
  auto under = [&](const std::string& core) {
    if (!selectBlasCore(core)) throw std::runtime_error("OpenBLAS did not switch to " + core);
    return planner.plan(obs);
  };
  for (int i = 0; i < std::max(1, warmup); ++i)
    r.plan_max_abs_diff =
        std::max(r.plan_max_abs_diff, maxPlanDifference(under(r.core), under(r.avx512_core)));
  const auto [own, avx512] =
      timeAlternately([&] { under(r.core); }, [&] { under(r.avx512_core); }, iterations);
  selectBlasCore(r.core);  // leave the process as it was
  r.available = true;
  r.iterations = int(own.size());
  std::tie(r.core_ms_mean, r.core_ms_p95) = meanAndP95(own);
  std::tie(r.avx512_ms_mean, r.avx512_ms_p95) = meanAndP95(avx512);
  return r;
}

GroundTruthPlanningBenchResult benchGroundTruthPlanning(const InvDriverConfig& config, int threads,
                                                        int iterations, int warmup) {
  if (!groundTruthPerception(config))
    throw std::invalid_argument("benchGroundTruthPlanning needs perception ground_truth");
  InvDriverPlannerOptions opts;
  opts.threads = threads;
  InvDriverPlanner planner(config, CameraRig::nuscenes(config.image_width, config.image_height),
                           opts);
  DatasetSample scene;
  scene.speed = 8;
  scene.target = {30, 0};
  for (int k = 1; k <= kRouteAheadPoints; ++k)  // for a config with route_points
    scene.route.emplace_back(kRouteAheadSpacing * k, 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 24; ++i) {  // lane lines and boundaries at several offsets and headings
    SampleMapElement el;
    el.cls = MapClass(i % 3);
    const double y0 = 14 * u(rng), slope = 0.3 * u(rng);
    for (int k = 0; k < kMapPoints; ++k) {
      const double x = -30 + 60.0 * k / (kMapPoints - 1);
      el.points.emplace_back(x, y0 + slope * x);
    }
    scene.map.push_back(el);
  }
  for (int i = 0; i < 12; ++i) {
    SampleAgent a;
    a.id = std::to_string(i);
    a.cls = AgentClass(i % 6);
    a.box = {30 * u(rng), 15 * u(rng), 3 * u(rng), 4.5, 1.9};
    a.velocity = {5 * u(rng), u(rng)};
    scene.agents.push_back(a);
  }
  for (int i = 0; i < warmup; ++i) planner.planScene(scene, 0);
  std::vector<double> ms;
  for (int i = 0; i < iterations; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    planner.planScene(scene, 0);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  GroundTruthPlanningBenchResult r;
  r.threads = threads;
  r.iterations = iterations;
  r.parameters = planner.parameterCount();
  std::tie(r.ms_mean, r.ms_p95) = meanAndP95(ms);
  return r;
}

std::pair<double, double> meanAndP95(const std::vector<double>& v) {
  return {mean(v), percentile(v, 0.95)};
}

}  // namespace invd
