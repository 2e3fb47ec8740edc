#include "planner/invdriver/train/previous_keyframe.h"

#include "planner/invdriver/model/ego_motion.h"

namespace invd {
namespace {

OdometryReading odometry(const DatasetSample& s) { return {s.time, s.speed, s.yaw_rate}; }

}  // namespace

PreviousKeyframes previousKeyframes(const std::vector<SampleRef>& samples) {
  PreviousKeyframes p;
  const int64_t b = int64_t(samples.size());
  p.motion = torch::zeros({b, 3});
  p.valid = torch::zeros({b});
  for (int64_t j = 0; j < b; ++j) {
    const auto& [shard, sample] = samples[size_t(j)];
    const auto k = sample - shard->samples.data();
    const bool inside = k > 0 && size_t(k) < shard->samples.size();
    const DatasetSample* before = inside ? &shard->samples[size_t(k) - 1] : nullptr;
    const bool found = before && temporalPredecessor(odometry(*before), odometry(*sample));
    p.refs.emplace_back(shard, found ? before : sample);
    p.found.push_back(found);
    if (!found) continue;
    const EgoMotion m = deadReckoning(odometry(*before), odometry(*sample));
    p.motion[j][0] = m.dx;
    p.motion[j][1] = m.dy;
    p.motion[j][2] = m.dyaw;
    p.valid[j] = 1.0;
  }
  return p;
}

void addCachedPreviousBev(const BevCache& cache, const std::vector<size_t>& indices,
                          const PreviousKeyframes& prev, ModelInput* input) {
  std::vector<size_t> at(indices);
  for (size_t j = 0; j < at.size(); ++j)
    if (prev.found[j]) at[j] -= 1;
  input->bev_prev = cache.read(at);
  input->prev_motion = prev.motion;
  input->prev_valid = prev.valid;
}

void addComputedPreviousBev(InvDriverModel& model, const PreviousKeyframes& prev,
                            ModelInput* input) {
  torch::NoGradGuard no_grad;
  ModelInput images;  // the images alone: no loss targets are built for the previous keyframes
  addCameraInputs(prev.refs, model->config(), &images);
  input->bev_prev = model->trunkBev(images);
  input->prev_motion = prev.motion;
  input->prev_valid = prev.valid;
}

}  // namespace invd
