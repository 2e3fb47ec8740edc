// InVDriver as a Planner: builds the model's tensors from an Observation (six uint8 images in
// the rig's camera names, ego status, command), runs it, and converts its outputs to world
// types. Torch-free header (pimpl), so the loop and tools include it cheaply.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "planner/dataset.h"
#include "planner/invdriver/model/config.h"
#include "planner/planner.h"
#include "sim/world/camera_rig.h"

namespace invd {

struct InvDriverPlannerOptions {
  std::string checkpoint;              // empty: freshly initialised weights (tests, benchmarks)
  int threads = 2;                     // torch::set_num_threads on construction
  double map_score_threshold = 0.5;    // debug map elements shown
  double agent_score_threshold = 0.5;  // debug agents shown
  uint64_t seed = 0;                   // initialisation when there is no checkpoint
  bool retain_freed_memory = true;     // call retainFreedMemory() (runtime.h) on construction
  bool reference_kernels = false;      // InvDriverModelImpl::setReferenceKernels (A/B baseline)
};

class InvDriverPlanner : public Planner {
 public:
  // The rig gives each camera's intrinsics at its own width x height and its extrinsics; images
  // in the Observation are matched to it by camera name and resized to the model's input size.
  // Throws std::runtime_error if the checkpoint's architecture differs from `config`.
  InvDriverPlanner(const InvDriverConfig& config, const CameraRig& rig,
                   const InvDriverPlannerOptions& options = {});
  ~InvDriverPlanner() override;
  // The model built from the config stored in the checkpoint.
  static std::unique_ptr<InvDriverPlanner> fromCheckpoint(const std::string& checkpoint,
                                                          const CameraRig& rig,
                                                          InvDriverPlannerOptions options = {});

  std::string name() const override { return "invdriver"; }
  // Camera perception only; on ground-truth perception the scene comes through planScene.
  bool needsImages() const override;
  // All K_I modes, each scored by planModeScores (decode.h: 1 minus the largest risk of a
  // predicted agent in its way), chosen = the command's mode (the command selects the mode, not
  // the score), debug: map elements and agents with their futures, most likely first (ego
  // frame), above the score thresholds. Throws std::invalid_argument if a camera image is missing
  // or its size differs from the rig's, std::logic_error on ground-truth perception.
  Plan plan(const Observation& obs) override;
  // Ground-truth perception: the plan for a scene as labelScene describes it (ego status,
  // command and target included), seen through the config's noise keyed by `noise_key`. Throws
  // std::logic_error on camera perception.
  Plan planScene(const DatasetSample& scene, uint64_t noise_key);

  const InvDriverConfig& config() const;
  int64_t parameterCount() const;
  struct Timing {
    double preprocess_ms = 0, model_ms = 0, postprocess_ms = 0;
    double total() const { return preprocess_ms + model_ms + postprocess_ms; }
  };
  Timing lastTiming() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace invd
