#include "planner/invdriver/inference.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "planner/invdriver/batch.h"
#include "planner/invdriver/layers.h"
#include "planner/invdriver/model.h"
#include "planner/invdriver/runtime.h"

namespace invd {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

struct InvDriverPlanner::Impl {
  InvDriverConfig config;
  InvDriverPlannerOptions options;
  CameraRig rig;
  InvDriverModel model{nullptr};
  Timing timing;

  Impl(const InvDriverConfig& c, const CameraRig& r, const InvDriverPlannerOptions& o)
      : config(c), options(o), rig(r) {
    validate(config);
    if (int(rig.cameras.size()) != config.num_cameras)
      throw std::invalid_argument("InvDriverPlanner: the rig has " +
                                  std::to_string(rig.cameras.size()) + " cameras, the model " +
                                  std::to_string(config.num_cameras));
    if (options.retain_freed_memory) retainFreedMemory();
    torch::set_num_threads(std::max(1, options.threads));
    torch::manual_seed(options.seed);
    model = InvDriverModel(config);
    if (!options.checkpoint.empty()) loadCheckpoint(options.checkpoint, model);
    model->eval();
  }

  // `mode` is the plan's mode (planMode of the command).
  Plan postprocess(const ModelOutput& out, int mode) const {
    Plan plan;
    plan.dt = config.plan_dt;
    auto traj = out.plan[0].contiguous();  // (K, P, 2)
    auto tr = traj.accessor<float, 3>();
    for (int64_t m = 0; m < traj.size(0); ++m) {
      Trajectory t;
      for (int64_t p = 0; p < traj.size(1); ++p) t.points.emplace_back(tr[m][p][0], tr[m][p][1]);
      t.score = m == mode ? 1.0 : 0.0;
      plan.modes.push_back(std::move(t));
    }
    plan.chosen = mode;

    const BevRange range = BevRange::of(config);
    auto map_scores = torch::sigmoid(out.map_logits[0]);  // (M, C)
    auto [mscore, mcls] = map_scores.max(-1);
    auto mpts = range.denormalize(out.map_points[0]).contiguous();  // (M, P, 2)
    auto ms = mscore.accessor<float, 1>();
    auto mc = mcls.accessor<int64_t, 1>();
    auto mp = mpts.accessor<float, 3>();
    for (int64_t i = 0; i < mpts.size(0); ++i) {
      if (ms[i] < options.map_score_threshold) continue;
      MapElement e;
      e.cls = MapClass(mc[i]);
      e.closed = e.cls == MapClass::ped_crossing;
      for (int64_t p = 0; p < mpts.size(1); ++p) e.points.emplace_back(mp[i][p][0], mp[i][p][1]);
      plan.debug.map.push_back(std::move(e));
    }

    auto agent_scores = torch::sigmoid(out.agent_logits[0]);
    auto [ascore, acls] = agent_scores.max(-1);
    auto boxes = out.agent_boxes[0].contiguous();
    auto motion = out.motion[0].contiguous();  // (A, N_I, N_P, 2)
    auto mode_scores = torch::softmax(out.motion_logits[0], -1).contiguous();
    auto as = ascore.accessor<float, 1>();
    auto ac = acls.accessor<int64_t, 1>();
    auto bx = boxes.accessor<float, 2>();
    auto mo = motion.accessor<float, 4>();
    auto msc = mode_scores.accessor<float, 2>();
    for (int64_t i = 0; i < boxes.size(0); ++i) {
      if (as[i] < options.agent_score_threshold) continue;
      Agent a;
      a.id = "det" + std::to_string(i);
      a.cls = AgentClass(ac[i]);
      a.box.x = bx[i][0];
      a.box.y = bx[i][1];
      a.box.length = std::exp(double(bx[i][2]));
      a.box.width = std::exp(double(bx[i][3]));
      a.box.yaw = std::atan2(double(bx[i][4]), double(bx[i][5]));
      a.velocity = Vec2(bx[i][6], bx[i][7]);
      a.speed = a.velocity.norm();
      std::vector<int64_t> order(size_t(motion.size(1)));
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(),
                [&](int64_t x, int64_t y) { return msc[i][x] > msc[i][y]; });
      std::vector<Polyline> futures;
      for (int64_t m : order) {
        Polyline f;
        for (int64_t p = 0; p < motion.size(2); ++p)
          f.emplace_back(a.box.x + mo[i][m][p][0], a.box.y + mo[i][m][p][1]);
        futures.push_back(std::move(f));
      }
      plan.debug.agents.push_back(std::move(a));
      plan.debug.agent_futures.push_back(std::move(futures));
    }
    return plan;
  }
};

InvDriverPlanner::InvDriverPlanner(const InvDriverConfig& config, const CameraRig& rig,
                                   const InvDriverPlannerOptions& options)
    : impl_(std::make_unique<Impl>(config, rig, options)) {}

InvDriverPlanner::~InvDriverPlanner() = default;

std::unique_ptr<InvDriverPlanner> InvDriverPlanner::fromCheckpoint(
    const std::string& checkpoint, const CameraRig& rig, InvDriverPlannerOptions options) {
  options.checkpoint = checkpoint;
  return std::make_unique<InvDriverPlanner>(readCheckpointConfig(checkpoint), rig, options);
}

Plan InvDriverPlanner::plan(const Observation& obs, const Scene&) {
  Impl& m = *impl_;
  torch::InferenceMode guard;
  auto t0 = Clock::now();
  const ModelInput in = observationInput(obs, m.rig, m.config);  // the training preprocessing
  const int mode = int(planMode(m.config, int64_t(obs.command)));
  m.timing.preprocess_ms = msSince(t0);
  auto t1 = Clock::now();
  ModelOutput out = m.model(in);
  m.timing.model_ms = msSince(t1);
  auto t2 = Clock::now();
  Plan plan = m.postprocess(out, mode);
  m.timing.postprocess_ms = msSince(t2);
  return plan;
}

const InvDriverConfig& InvDriverPlanner::config() const { return impl_->config; }
int64_t InvDriverPlanner::parameterCount() const { return invd::parameterCount(*impl_->model); }
InvDriverPlanner::Timing InvDriverPlanner::lastTiming() const { return impl_->timing; }

}  // namespace invd
