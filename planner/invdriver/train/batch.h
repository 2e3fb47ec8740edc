// Dataset samples -> an InVDriver batch: decoded, resized, ImageNet-normalised images with the
// rig's intrinsics and extrinsics, ego status and command (ModelInput), and the loss targets.
#pragma once

#include <torch/torch.h>

#include <utility>
#include <vector>

#include "planner/bev_raster.h"
#include "planner/dataset.h"
#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/losses.h"
#include "planner/planner.h"
#include "sim/world/camera_rig.h"

namespace invd {

// A sample and the shard it came from (the rig lives in the shard).
using SampleRef = std::pair<const Shard*, const DatasetSample*>;

struct Batch {
  ModelInput input;
  std::vector<SampleTargets> targets;
};

// with_images = false leaves images, intrinsics and extrinsics undefined (ego-status-only
// models, ground-truth perception): no JPEG is decoded. On ground-truth perception input.gt is
// the scene as the config's noise perceives it (perceiveWithNoise, keyed by scenario, seed and
// time), and the targets' agents are those perceived agents (their futures move with them;
// false agents have none), so that agent slot k is target agent k. With images and loss.depth
// the targets carry depthTargets, with bev_heads addBevTargets. Throws ShardError if a
// sample's camera count differs from the config's or an image does not decode.
Batch makeBatch(const std::vector<SampleRef>& samples, const InvDriverConfig& cfg,
                bool with_images = true);

// One sample's targets: at most cfg.map_instances map elements (nearest to the ego first,
// resampled to cfg.map_points) and cfg.agent_queries agents (nearest first); agent futures as
// offsets from the current centre (cfg.motion_points steps), ego future (cfg.plan_points).
SampleTargets makeTargets(const DatasetSample& sample, const InvDriverConfig& cfg);

// The ground-truth scene input (model.h) of samples' targets, padded to the largest count of
// map elements and of agents in the samples (at least 1; at most the config's M_I and N_O).
GroundTruthScene groundTruthScene(const std::vector<SampleTargets>& perceived,
                                  const InvDriverConfig& cfg);

// A model input of ground-truth perception for one scene as a privileged planner is told it
// (batch 1): ego status, command and target from the sample, with the config's noise keyed by
// `noise_key`.
ModelInput groundTruthInput(const DatasetSample& scene, const InvDriverConfig& cfg,
                            uint64_t noise_key);

// A sample's depth targets for the depth head, (C, H8, W8) float metres (0: sky) on the stride-8
// grid of the config's image size. Throws ShardError naming the shard if the sample carries no
// depth (shards before version 3, or recorded without it) or depth of another grid.
torch::Tensor depthTargets(const Shard& shard, const DatasetSample& sample,
                           const InvDriverConfig& cfg);

// The BevRaster of a sample on the config's BEV grid as the targets' bev_* tensors.
void addBevTargets(const DatasetSample& sample, const InvDriverConfig& cfg, SampleTargets* t);

// The model's BEV grid: bev_size_x x bev_size_y cells over the config's range.
BevGrid modelBevGrid(const InvDriverConfig& cfg);

// A route ahead (sim/world/route_ahead.h) as (6, 2) float; throws ShardError naming `where` if it
// does not hold six points (samples of shard versions before 4).
torch::Tensor routeTensor(const std::vector<Vec2>& route, const std::string& where);

// One sample's six images as (C, 3, H, W) float at the config's size, ImageNet-normalised, and
// the matching intrinsics (C, 3, 3) (K scaled with the resize) and extrinsics (C, 4, 4).
struct CameraTensors {
  torch::Tensor images, intrinsics, extrinsics;
};
CameraTensors cameraTensors(const Shard& shard, const DatasetSample& sample,
                            const InvDriverConfig& cfg);

// The samples' camera tensors stacked into input's images, intrinsics and extrinsics (B, C, ...).
void addCameraInputs(const std::vector<SampleRef>& samples, const InvDriverConfig& cfg,
                     ModelInput* input);

// ImageNet RGB statistics (0..1 scale).
constexpr float kImageMean[3] = {0.485f, 0.456f, 0.406f};
constexpr float kImageStd[3] = {0.229f, 0.224f, 0.225f};

// The one image preprocessing of training and inference: an RGB image resized to width x height
// (area averaging when shrinking, bilinear otherwise) and ImageNet-normalised, (3, H, W) float.
torch::Tensor imageTensor(const CameraImage& image, int64_t width, int64_t height);

// A camera's intrinsics K (row-major 3 x 3, pixels of an image_w x image_h image) scaled to the
// config's input size, (3, 3), and its ego -> camera transform from camera -> ego (row-major
// 4 x 4), (4, 4).
std::pair<torch::Tensor, torch::Tensor> cameraMatrices(const double* K, const double* camera_to_ego,
                                                       double image_w, double image_h,
                                                       const InvDriverConfig& cfg);

// The model input of one observation (batch 1): the images matched to the rig by camera name
// (or in rig order when unnamed). Throws std::invalid_argument for a missing image or one whose
// size differs from the rig's.
ModelInput observationInput(const Observation& obs, const CameraRig& rig,
                            const InvDriverConfig& cfg);

}  // namespace invd
