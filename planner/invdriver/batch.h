// Dataset samples -> an InVDriver batch: decoded, resized, ImageNet-normalised images with the
// rig's intrinsics and extrinsics, ego status and command (ModelInput), and the loss targets.
#pragma once

#include <torch/torch.h>

#include <utility>
#include <vector>

#include "planner/dataset.h"
#include "planner/invdriver/config.h"
#include "planner/invdriver/losses.h"
#include "planner/invdriver/model.h"

namespace invd {

// A sample and the shard it came from (the rig lives in the shard).
using SampleRef = std::pair<const Shard*, const DatasetSample*>;

struct Batch {
  ModelInput input;
  std::vector<SampleTargets> targets;
};

// with_images = false leaves images, intrinsics and extrinsics undefined (ego-status-only
// models): no JPEG is decoded. Throws ShardError if a sample's camera count differs from the
// config's or an image does not decode.
Batch makeBatch(const std::vector<SampleRef>& samples, const InvDriverConfig& cfg,
                bool with_images = true);

// One sample's targets: at most cfg.map_instances map elements (nearest to the ego first,
// resampled to cfg.map_points) and cfg.agent_queries agents (nearest first); agent futures as
// offsets from the current centre (cfg.motion_points steps), ego future (cfg.plan_points).
SampleTargets makeTargets(const DatasetSample& sample, const InvDriverConfig& cfg);

// One sample's six images as (C, 3, H, W) float at the config's size, ImageNet-normalised, and
// the matching intrinsics (C, 3, 3) (K scaled with the resize) and extrinsics (C, 4, 4).
struct CameraTensors {
  torch::Tensor images, intrinsics, extrinsics;
};
CameraTensors cameraTensors(const Shard& shard, const DatasetSample& sample,
                            const InvDriverConfig& cfg);

// ImageNet RGB statistics (0..1 scale).
constexpr float kImageMean[3] = {0.485f, 0.456f, 0.406f};
constexpr float kImageStd[3] = {0.229f, 0.224f, 0.225f};

}  // namespace invd
