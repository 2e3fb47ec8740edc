#include "sim/loop/dataset_recorder.h"

#include <map>
#include <random>

#include "planner/planner_factory.h"
#include "planner/scene_labels.h"
#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {
namespace {

struct Snapshot {
  Pose2 ego;
  std::map<std::string, Vec2> agents;
};

// Agent futures (and, with `ego`, the ego's) from the rollout's history after `tick`.
void fillFutures(DatasetSample& s, const std::vector<Snapshot>& history, size_t tick, int step,
                 const Pose2& at, bool ego = true) {
  for (int k = 1; k <= kFutureSteps; ++k) {
    const size_t t = tick + size_t(k * step);
    const bool have = t < history.size();
    if (ego) {
      s.ego_future.push_back(have ? worldToEgo(at, history[t].ego.position()) : Vec2(0, 0));
      s.ego_future_valid.push_back(have);
    }
    for (auto& a : s.agents) {
      const auto it = have ? history[t].agents.find(a.id) : history[0].agents.end();
      const bool valid = have && it != history[t].agents.end();
      a.future.push_back(valid ? worldToEgo(at, it->second) : Vec2(0, 0));
      a.future_valid.push_back(valid);
    }
  }
}

Shard emptyShard(const RunContext& ctx, const CameraRig& rig) {
  Shard shard;
  shard.scenario = ctx.spec.name;
  shard.seed = ctx.seed;
  shard.map = ctx.spec.map_path;
  for (const Camera& c : rig.cameras) {
    ShardCamera sc;
    sc.name = c.name;
    sc.width = c.width;
    sc.height = c.height;
    const Eigen::Matrix3d K = c.K();
    const Eigen::Matrix4d T = c.cameraToEgo();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) sc.K[size_t(r * 3 + k)] = K(r, k);
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) sc.camera_to_ego[size_t(r * 4 + k)] = T(r, k);
    shard.rig.push_back(sc);
  }
  return shard;
}

Snapshot snapshot(const Scene& scene) {
  Snapshot snap;
  snap.ego = scene.ego.pose;
  for (const auto& a : scene.agents) snap.agents[a.id] = a.box.centre();
  return snap;
}

void addDepth(const std::vector<CameraDepth>& depths, int stride, DatasetSample* s) {
  for (const auto& d : depths) {
    s->depth_cm.push_back(poolDepth(d, stride));
    s->depth_w = (d.width + stride - 1) / stride;
    s->depth_h = (d.height + stride - 1) / stride;
  }
}

}  // namespace

std::vector<uint8_t> drivableMask(const DrivableAreaIndex& area, const Pose2& ego) {
  std::vector<uint8_t> bits((size_t(kDrivableW) * kDrivableH + 7) / 8, 0);
  for (int row = 0; row < kDrivableH; ++row)
    for (int col = 0; col < kDrivableW; ++col) {
      const Vec2 local(-kRangeX + (col + 0.5) * kDrivableCell,
                       -kRangeY + (row + 0.5) * kDrivableCell);
      if (!area.nearDrivable(egoToWorld(ego, local), 0.0)) continue;
      const size_t i = size_t(row) * kDrivableW + size_t(col);
      bits[i / 8] = uint8_t(bits[i / 8] | (1u << (i % 8)));
    }
  return bits;
}

DatasetSample labelScene(const Scene& scene, const ExtractedMap& map) {
  return labelScene(scene, map.near(scene.ego.pose.position(), std::hypot(kRangeX, kRangeY) + 1));
}

Shard recordExpertRollout(const RunContext& ctx, SceneRenderer& renderer, const CameraRig& rig,
                          const DatasetOptions& options) {
  Shard shard = emptyShard(ctx, rig);
  renderer.setStaticMap(ctx.map.elements, ctx.map.drivable);
  const DrivableAreaIndex area(ctx.map.drivable);
  std::vector<Snapshot> history;
  std::vector<std::pair<size_t, Pose2>> keyframes;  // history index and ego pose
  std::vector<CameraImage> images;
  std::vector<CameraDepth> depths;
  auto observe = [&](const TickView& view) {
    const Scene& scene = view.scene;
    history.push_back(snapshot(scene));
    const size_t tick = history.size() - 1;
    if (tick % size_t(options.keyframe_ticks) != 0) return;
    DatasetSample s = labelScene(scene, ctx.map);
    if (options.images) {
      renderer.render(scene, rig, &images, options.depth_stride > 0 ? &depths : nullptr);
      for (const auto& im : images) s.jpeg.push_back(encodeJpeg(im, options.jpeg_quality));
      if (options.depth_stride > 0) addDepth(depths, options.depth_stride, &s);
      s.drivable = drivableMask(area, scene.ego.pose);
    }
    shard.samples.push_back(std::move(s));
    keyframes.push_back({tick, scene.ego.pose});
  };
  const auto expert = makePlanner("sumo-expert");
  runClosedLoop(ctx, *expert, observe);
  for (size_t i = 0; i < shard.samples.size(); ++i)
    fillFutures(shard.samples[i], history, keyframes[i].first, options.keyframe_ticks,
                keyframes[i].second);
  return shard;
}

Shard recordMixtureRollout(const RunContext& ctx, LabelledPlanner& planner, SceneRenderer& renderer,
                           const CameraRig& rig, const DatasetOptions& options) {
  Shard shard = emptyShard(ctx, rig);
  renderer.setStaticMap(ctx.map.elements, ctx.map.drivable);
  const DrivableAreaIndex area(ctx.map.drivable);
  std::vector<Snapshot> history;  // history[i] is the state at time i * step
  std::vector<std::pair<size_t, Pose2>> keyframes;
  std::vector<CameraImage> images;
  std::vector<CameraDepth> depths;
  const double step = ctx.loop.step;
  const int per_plan = std::max(1, int(std::lround(ctx.loop.replan_period / step)));
  planner.on_plan = [&](const MixtureCall& call) {
    if (history.empty()) history.push_back(snapshot(call.scene));  // the state before step 1
    DatasetSample s = labelScene(call.scene, ctx.map);
    const std::vector<CameraImage>* views = &call.obs.images;
    if (views->empty() && options.images) {  // the planner's own views carry no depth
      renderer.render(call.scene, rig, &images, options.depth_stride > 0 ? &depths : nullptr);
      if (options.depth_stride > 0) addDepth(depths, options.depth_stride, &s);
      views = &images;
    }
    if (options.images) {
      for (const auto& im : *views) s.jpeg.push_back(encodeJpeg(im, options.jpeg_quality));
      s.drivable = drivableMask(area, call.scene.ego.pose);
    }
    const Trajectory& label = call.teacher.best();
    for (int k = 0; k < kFutureSteps; ++k) {
      const bool have = size_t(k) < label.points.size();
      s.ego_future.push_back(have ? label.points[size_t(k)] : Vec2(0, 0));
      s.ego_future_valid.push_back(have);
    }
    keyframes.push_back({size_t(std::lround(call.scene.time / step)), call.scene.ego.pose});
    shard.samples.push_back(std::move(s));
  };
  const auto observe = [&](const TickView& view) { history.push_back(snapshot(view.scene)); };
  try {
    runClosedLoop(ctx, planner, observe);
  } catch (...) {
    planner.on_plan = nullptr;  // it refers to this frame's locals
    throw;
  }
  planner.on_plan = nullptr;
  for (size_t i = 0; i < shard.samples.size(); ++i)
    fillFutures(shard.samples[i], history, keyframes[i].first, per_plan, keyframes[i].second,
                /*ego=*/false);
  return shard;
}

ScenarioSpec varyScenario(const ScenarioSpec& spec, int seed) {
  const auto* name = reinterpret_cast<const uint8_t*>(spec.name.data());
  std::seed_seq seq{uint32_t(seed), crc32(name, spec.name.size())};
  std::mt19937_64 rng(seq);
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (double(rng() >> 11) * 0x1.0p-53);
  };
  ScenarioSpec s = spec;
  const double density = uniform(0.7, 1.3);
  s.traffic.vehicles_per_hour *= density;
  s.traffic.initial_vehicles = int(std::lround(s.traffic.initial_vehicles * density));
  s.traffic.pedestrians_per_hour *= uniform(0.7, 1.3);
  s.render.sun_elevation = std::clamp(spec.render.sun_elevation + uniform(-25, 25), 5.0, 85.0);
  s.render.sun_azimuth = spec.render.sun_azimuth + uniform(-90, 90);
  s.render.fog =
      std::clamp(spec.render.fog + (uniform(0, 1) < 0.25 ? uniform(0, 0.4) : 0.0), 0.0, 1.0);
  s.render.brightness = std::clamp(spec.render.brightness * uniform(0.8, 1.2), 0.2, 2.0);
  return s;
}

}  // namespace invd
