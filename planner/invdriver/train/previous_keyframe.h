// The temporal BEV input of dataset samples (temporal_bev): each sample's previous keyframe in its
// rollout's shard, the ego motion since then by dead reckoning (model/ego_motion.h), and that
// keyframe's trunk BEV features, from a BevCache or from its images.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/bev_cache.h"

namespace invd {

struct PreviousKeyframes {
  // The sample before each one in its shard where that is its previous tick (temporalPredecessor),
  // else the sample itself (then found is false and valid 0).
  std::vector<SampleRef> refs;
  std::vector<bool> found;
  torch::Tensor motion;  // (B, 3): the current ego pose in the previous keyframe's ego frame
  torch::Tensor valid;   // (B) float, 1 where found
};
PreviousKeyframes previousKeyframes(const std::vector<SampleRef>& samples);

// Sets input->bev_prev, prev_motion and prev_valid. `indices` are the samples' split indices
// (ShardDataset lists a shard's samples at consecutive indices, so a previous keyframe is the
// index before).
void addCachedPreviousBev(const BevCache& cache, const std::vector<size_t>& indices,
                          const PreviousKeyframes& prev, ModelInput* input);
// The same from the previous keyframes' images through the model's trunk (no gradient).
void addComputedPreviousBev(InvDriverModel& model, const PreviousKeyframes& prev,
                            ModelInput* input);

}  // namespace invd
