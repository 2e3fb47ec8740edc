// The InVDriver model: backbone -> BEV encoder -> map decoder and agent decoder -> motion
// decoder -> planning head, on a batch of tensors; plus checkpoints that carry their config.
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "planner/invdriver/model/agent_decoder.h"
#include "planner/invdriver/model/backbone.h"
#include "planner/invdriver/model/bev_encoder.h"
#include "planner/invdriver/model/bev_heads.h"
#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/depth_head.h"
#include "planner/invdriver/model/gt_perception.h"
#include "planner/invdriver/model/map_decoder.h"
#include "planner/invdriver/model/motion_decoder.h"
#include "planner/invdriver/model/planning_head.h"
#include "planner/invdriver/model/temporal_fusion.h"

namespace invd {

struct ModelInput {
  torch::Tensor images;      // (B, C, 3, H, W) float, ImageNet-normalised RGB, rig order
  torch::Tensor intrinsics;  // (B, C, 3, 3) pixels of the H x W input
  torch::Tensor extrinsics;  // (B, C, 4, 4) ego -> camera (x right, y down, z forward)
  torch::Tensor ego_status;  // (B, 3): speed (m/s), acceleration (m/s^2), yaw rate (rad/s)
  torch::Tensor command;     // (B) int64: 0 right, 1 left, 2 straight (Command's order)
  torch::Tensor target;      // (B, 2): navigation target point, ego frame, metres
  torch::Tensor route;       // (B, 6, 2): the route ahead, ego frame, metres (route_points)
  // perception: ground_truth reads this instead of the images (which it leaves undefined).
  GroundTruthScene gt;
  // (B, d, Hb, Wb): the trunk's BEV features (a BevCache's): given, camera perception starts
  // from them and reads no images (backbone, depth head, BEV encoder and dense heads are skipped).
  torch::Tensor bev;
  // temporal_bev: the previous tick's trunk BEV features (B, d, Hb, Wb) (an earlier output's
  // `bev`), the current ego pose in that tick's ego frame (B, 3: EgoMotion) and whether sample b
  // has one (B, 1 or 0). Undefined: no sample has a previous tick.
  torch::Tensor bev_prev, prev_motion, prev_valid;
};

struct ModelOutput {
  // (B, d, Hb, Wb), the trunk's (before temporal fusion); undefined on ground-truth perception
  torch::Tensor bev;
  torch::Tensor depth_logits;  // (B, C, depth_bins, H8, W8) with a depth head
  BevHeadsOutput dense;        // with bev_heads
  // With trunk_only everything below stays undefined.
  torch::Tensor map_points;     // (B, M_I, M_P, 2) normalised [0, 1] over the range
  torch::Tensor map_logits;     // (B, M_I, 3)
  torch::Tensor agent_logits;   // (B, N_O, 6)
  torch::Tensor agent_boxes;    // (B, N_O, 8): x, y, log l, log w, sin, cos, vx, vy
  torch::Tensor motion;         // (B, N_O, N_I, N_P, 2) metres, relative to the agent centre
  torch::Tensor motion_logits;  // (B, N_O, N_I)
  torch::Tensor plan;           // (B, K_I, K_P, 2) ego-frame positions, metres
  torch::Tensor plan_chosen;    // (B, K_P, 2): the mode planMode() names
  MapDecoderOutput map;         // with per-layer outputs (camera perception)
  AgentDecoderOutput agents;    // with per-layer outputs (camera perception)
};

class InvDriverModelImpl : public torch::nn::Module {
 public:
  explicit InvDriverModelImpl(const InvDriverConfig& config);
  ModelOutput forward(const ModelInput& input);
  const InvDriverConfig& config() const { return config_; }
  // Camera perception: the trunk's BEV features of the images alone (ModelOutput::bev), as the
  // previous tick's input of a temporal_bev model.
  torch::Tensor trunkBev(const ModelInput& input);
  // True: inference through LibTorch's own kernels only, as before the speed work (no own
  // batched products, no cached constant queries); the A/B baseline of `invdrive bench planner`.
  // Outputs agree to float rounding either way.
  void setReferenceKernels(bool reference);

  // Camera perception only (null on ground truth).
  Backbone backbone{nullptr};
  DepthHead depth_head{nullptr};  // depth_bins > 0 only
  BevEncoder bev_encoder{nullptr};
  BevHeads bev_heads{nullptr};              // bev_heads only
  TemporalFusion temporal_fusion{nullptr};  // temporal_bev only
  MapDecoder map_decoder{nullptr};
  AgentDecoder agent_decoder{nullptr};
  GtPerception gt_perception{nullptr};  // ground-truth perception only
  MotionDecoder motion_decoder{nullptr};
  PlanningHead planning_head{nullptr};

 private:
  // What prediction and planning read of the scene, from either perception.
  struct SceneQueries {
    torch::Tensor agent_features, agent_centres01, map_features, map_centres01;
    torch::Tensor agent_mask, map_mask;  // camera perception: agent_mask_score's, or undefined
  };
  SceneQueries perceiveCameras(const ModelInput& in, ModelOutput& out);
  // Images -> out.bev, with the depth head's logits and the dense heads' outputs.
  void encodeBev(const ModelInput& in, ModelOutput& out);
  SceneQueries perceiveGroundTruth(const ModelInput& in, ModelOutput& out);

  InvDriverConfig config_;
};
TORCH_MODULE(InvDriverModel);

int64_t parameterCount(const torch::nn::Module& m);

// Random inputs of the right shapes (tests, benchmarks): images ~ N(0, 1), the nuScenes-like rig
// at the config's image size, zero ego status and target, command straight.
ModelInput randomInput(const InvDriverConfig& config, int64_t batch);

// A checkpoint is a torch archive of the parameters and buffers plus "invd_config" (JSON).
void saveCheckpoint(const std::string& path, InvDriverModel& model);
// The config a checkpoint was trained with.
InvDriverConfig readCheckpointConfig(const std::string& path);
// The checkpoint at `in` written to `out` (which may be `in`) under `config`, which must have
// the checkpoint's architecture (architectureMismatches empty): how its plans are decoded or how
// it would train on changes, its weights do not. Throws std::invalid_argument listing the
// differences otherwise.
void rewriteCheckpointConfig(const std::string& in, const InvDriverConfig& config,
                             const std::string& out);
// Loads into a model built from a config; throws std::runtime_error listing the differences if
// the checkpoint's architecture differs.
void loadCheckpoint(const std::string& path, InvDriverModel& model);
// Starts a model from a checkpoint whose architecture differs only in its inputs (navigation,
// route_points, ego_status), plan prior (plan_prior) or temporal input (temporal_bev, whose fusion
// starts as the identity): every parameter and buffer the checkpoint holds is loaded, the model's
// others keep their initial values (a new target input starts at zero output). Returns the names
// left at their initial values; throws std::runtime_error for any other difference or a shape
// mismatch.
std::vector<std::string> initFromCheckpoint(const std::string& path, InvDriverModel& model);
// Loads a trained ego-MLP checkpoint (of planPriorConfig's architecture) into the plan prior of
// a plan_prior model and zeroes the decoder head's output layer, so that the model's plan starts
// as the ego-MLP's and the decoder learns the scene's correction. Throws std::runtime_error for a
// model without the prior or an ego-MLP of another architecture or inputs.
void initPlanPrior(const std::string& ego_mlp_path, InvDriverModel& model);

}  // namespace invd
