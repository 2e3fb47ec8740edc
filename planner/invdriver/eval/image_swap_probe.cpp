#include "planner/invdriver/eval/image_swap_probe.h"

#include "planner/invdriver/eval/median.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

void ImageSwapProbe::add(const ModelOutput& out, InvDriverModel& model, const ModelInput& in,
                         const InvDriverConfig& cfg, const std::vector<bool>& braking_lead) {
  ModelInput swapped = in;
  swapped.images = in.images.roll(1, 0);
  swapped.intrinsics = in.intrinsics.roll(1, 0);
  swapped.extrinsics = in.extrinsics.roll(1, 0);
  const ModelOutput s = model->forward(swapped);
  const BevRange range = BevRange::of(cfg);
  auto dist = [](const torch::Tensor& a, const torch::Tensor& b) {
    return (a - b).norm(2, -1).mean().item<double>();
  };
  plan_ += dist(out.plan, s.plan);
  const auto per_sample = (out.plan - s.plan).norm(2, -1).flatten(1).mean(1).to(torch::kDouble);
  for (size_t i = 0; i < braking_lead.size() && int64_t(i) < per_sample.size(0); ++i)
    if (braking_lead[i]) braking_lead_plan_m_.push_back(per_sample[int64_t(i)].item<double>());
  plan_other_ += dist(out.plan, out.plan.roll(1, 0));
  map_ += dist(range.denormalize(out.map_points), range.denormalize(s.map_points));
  agent_ += dist(out.agent_boxes.narrow(-1, 0, 2), s.agent_boxes.narrow(-1, 0, 2));
  const InvDriverConfig& mc = model->config();
  if (mc.plan_prior) {
    has_prior_ = true;
    const auto target = usesTarget(mc) ? in.target.to(out.plan.scalar_type()) : torch::Tensor();
    const auto status = in.ego_status.to(out.plan.scalar_type());
    correction_ += dist(out.plan, model->planning_head->priorPlan(status, target));
  }
  ++batches_;
}

nlohmann::json ImageSwapProbe::result() const {
  if (batches_ == 0) return nullptr;
  const double n = double(batches_);
  return {{"braking_lead_samples", braking_lead_plan_m_.size()},
          {"braking_lead_plan_m_median", braking_lead_plan_m_.empty()
                                             ? nlohmann::json()
                                             : nlohmann::json(median(braking_lead_plan_m_))},
          {"plan_m", plan_ / n},
          {"plan_share", plan_other_ > 0 ? plan_ / plan_other_ : 0.0},
          {"map_m", map_ / n},
          {"agent_m", agent_ / n},
          {"correction_m", has_prior_ ? nlohmann::json(correction_ / n) : nlohmann::json()}};
}

}  // namespace invd
