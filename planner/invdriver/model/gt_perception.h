// InVDriver's perception on ground truth (perception: ground_truth, MODEL.md "Perception
// modes"): the sample's map polylines and agent boxes encoded as the map and agent queries that
// the prediction and planning modules read, in place of the backbone, BEV and decoders. Map
// elements: point queries from each point's position plus an instance query (a point encoder
// pooled over the element, and its class), refined by intra-instance self-attention (the map
// decoder's added layers, switched by perception_intra). Agents: one query per box from its class,
// centre, size, heading and velocity.
#pragma once

#include <torch/torch.h>

#include "planner/invdriver/model/agent_decoder.h"
#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/layers.h"

namespace invd {

// The ground-truth scene a model on ground-truth perception reads: M map elements and A agents
// (any counts up to the config's M_I and N_O; a label of -1 marks an empty slot).
struct GroundTruthScene {
  torch::Tensor map_points;    // (B, M, M_P, 2) ego-frame metres
  torch::Tensor map_labels;    // (B, M) int64, MapClass order or -1
  torch::Tensor agent_boxes;   // (B, A, 8) box code (agent_decoder.h), ego frame
  torch::Tensor agent_labels;  // (B, A) int64, AgentClass order or -1
};

struct GtPerceptionOutput {
  torch::Tensor map_features;     // (B, M, d): mean over each element's refined points
  torch::Tensor map_centres01;    // (B, M, 2) normalised over the range
  torch::Tensor map_mask;         // (B, 1, 1, M) additive: 0 present, -1e9 empty
  torch::Tensor agent_features;   // (B, A, d)
  torch::Tensor agent_centres01;  // (B, A, 2)
  torch::Tensor agent_mask;       // (B, 1, 1, A) additive
  torch::Tensor map_points01;     // (B, M, M_P, 2): the input points, normalised
  torch::Tensor map_logits;       // (B, M, classes): +10 for the element's class, else -10
  torch::Tensor agent_logits;     // (B, A, classes): the same for the agents
};

class GtPerceptionImpl : public torch::nn::Module {
 public:
  explicit GtPerceptionImpl(const InvDriverConfig& config);
  GtPerceptionOutput forward(const GroundTruthScene& scene);

  PositionEncoder point_encoder{nullptr};
  Mlp instance_mlp{nullptr};
  torch::Tensor map_class_embed;                               // (map_classes, d)
  torch::nn::ModuleList intra_layers{nullptr}, ffns{nullptr};  // empty when perception_intra is off
  Mlp agent_mlp{nullptr};

 private:
  InvDriverConfig config_;
};
TORCH_MODULE(GtPerception);

// An additive key mask (B, 1, 1, N) from labels (B, N): 0 where label >= 0, -1e9 elsewhere (finite,
// so that a sample with no element gives a uniform, not a NaN, attention).
torch::Tensor keyMaskFromLabels(const torch::Tensor& labels);

// Hard logits from labels for the decoding of debug output and plan scores: +10 at the label,
// -10 elsewhere and for empty slots.
torch::Tensor logitsFromLabels(const torch::Tensor& labels, int64_t classes);

}  // namespace invd
