// How much InVDriver reads its cameras (open-loop evaluation): each sample of a batch is run
// again with the images (and rig) of the next sample in the batch, keeping its own ego status,
// command and target.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/model.h"

namespace invd {

class ImageSwapProbe {
 public:
  // One batch (at least two samples) and the model's output on it; braking_lead[i] marks the
  // samples whose expert slows for a lead vehicle (empty: none).
  void add(const ModelOutput& out, InvDriverModel& model, const ModelInput& in,
           const InvDriverConfig& cfg, const std::vector<bool>& braking_lead = {});
  // Null before any batch; else the mean displacement (m) of the planned points ("plan_m"),
  // predicted map points ("map_m") and agent centres ("agent_m"), and the plan's displacement as
  // a share of its displacement when the whole input is the other sample's ("plan_share"; 0:
  // the plan ignores the images, 1: it depends on nothing else). With a plan prior also the
  // mean distance of the planned points from the prior's ("correction_m"; 0: the decoder adds
  // nothing to the ego-MLP), else null. "braking_lead_samples" and "braking_lead_plan_m_median":
  // the median over the marked samples of their planned points' mean displacement (null if none).
  nlohmann::json result() const;

 private:
  double plan_ = 0, plan_other_ = 0, map_ = 0, agent_ = 0, correction_ = 0;
  bool has_prior_ = false;
  int64_t batches_ = 0;
  std::vector<double> braking_lead_plan_m_;
};

}  // namespace invd
