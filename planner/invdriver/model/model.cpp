#include "planner/invdriver/model/model.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "planner/invdriver/profiled_stage.h"
#include "sim/world/camera_rig.h"
#include "sim/world/route_ahead.h"

namespace invd {

InvDriverModelImpl::InvDriverModelImpl(const InvDriverConfig& config) : config_(config) {
  validate(config);
  if (groundTruthPerception(config)) {
    gt_perception = register_module("gt_perception", GtPerception(config));
  } else {
    backbone = register_module("backbone", Backbone(config));
    if (config.depth_bins > 0) depth_head = register_module("depth_head", DepthHead(config));
    bev_encoder = register_module("bev_encoder", BevEncoder(config));
    if (config.bev_heads) bev_heads = register_module("bev_heads", BevHeads(config));
    if (config.temporal_bev)
      temporal_fusion = register_module("temporal_fusion", TemporalFusion(config));
    map_decoder = register_module("map_decoder", MapDecoder(config));
    agent_decoder = register_module("agent_decoder", AgentDecoder(config));
  }
  motion_decoder = register_module("motion_decoder", MotionDecoder(config));
  planning_head = register_module("planning_head", PlanningHead(config));
}

InvDriverModelImpl::SceneQueries InvDriverModelImpl::perceiveCameras(const ModelInput& in,
                                                                     ModelOutput& out) {
  const auto& c = config_;
  if (in.bev.defined()) {
    TORCH_CHECK(in.bev.dim() == 4 && in.bev.size(1) == c.embed_dim &&
                    in.bev.size(2) == c.bev_size_y && in.bev.size(3) == c.bev_size_x,
                "InvDriverModel: bev must be (B, ", c.embed_dim, ", ", c.bev_size_y, ", ",
                c.bev_size_x, ")");
    out.bev = in.bev;
  } else {
    encodeBev(in, out);
  }
  if (c.trunk_only) return {};
  torch::Tensor bev = out.bev;  // what the decoders read
  if (temporal_fusion)
    bev = profiledStage("invd::temporal_fusion", [&] {
      return temporal_fusion(out.bev, in.bev_prev, in.prev_motion, in.prev_valid);
    });
  out.map = profiledStage("invd::map_decoder", [&] { return map_decoder(bev); });
  AgentSeeds seeds;
  torch::Tensor agent_mask;
  out.agents = profiledStage("invd::agent_decoder", [&] {
    if (!c.agent_queries_from_heatmap) return agent_decoder(bev);
    BevHeadsOutput dense = out.dense;
    if (!dense.heatmap.defined()) {  // cached BEV features: the trunk's heads, as they are
      torch::NoGradGuard no_grad;
      dense = bev_heads(out.bev);
    }
    seeds = heatmapSeeds(dense.heatmap, dense.boxes, c.agent_queries);
    if (c.agent_mask_score > 0)
      agent_mask = seedKeyMask(seeds, c.agent_mask_score).to(bev.scalar_type());
    return agent_decoder(bev, &seeds);
  });
  out.map_points = out.map.points;
  out.map_logits = out.map.logits;
  out.agent_logits = out.agents.logits;
  out.agent_boxes = out.agents.boxes;
  // Instance positions for positional encodings come from the predictions (no gradient).
  return {out.agents.features,
          out.agents.centres01.detach(),
          out.map.instance_features,
          out.map.points.mean(2).detach(),
          agent_mask,
          {}};
}

torch::Tensor InvDriverModelImpl::trunkBev(const ModelInput& in) {
  TORCH_CHECK(!groundTruthPerception(config_), "InvDriverModel: trunkBev needs camera perception");
  ModelOutput out;
  encodeBev(in, out);
  return out.bev;
}

void InvDriverModelImpl::encodeBev(const ModelInput& in, ModelOutput& out) {
  const auto& c = config_;
  TORCH_CHECK(in.images.dim() == 5 && in.images.size(1) == c.num_cameras && in.images.size(2) == 3,
              "InvDriverModel: images must be (B, ", c.num_cameras, ", 3, H, W)");
  torch::Tensor stride8, depth_probs;
  auto feats = profiledStage("invd::backbone", [&] {
    return backbone->forwardLevels(in.images, depth_head ? &stride8 : nullptr);
  });
  if (depth_head) {
    auto logits = profiledStage("invd::depth_head", [&] { return depth_head(stride8); });
    const int64_t b = in.images.size(0), cams = in.images.size(1);
    out.depth_logits = logits.view({b, cams, logits.size(1), logits.size(2), logits.size(3)});
    if (c.depth_lift) depth_probs = torch::softmax(logits, 1);
  }
  out.bev = profiledStage("invd::bev_encoder", [&] {
    return bev_encoder(feats, in.intrinsics, in.extrinsics, depth_probs);
  });
  if (bev_heads) out.dense = profiledStage("invd::bev_heads", [&] { return bev_heads(out.bev); });
}

InvDriverModelImpl::SceneQueries InvDriverModelImpl::perceiveGroundTruth(const ModelInput& in,
                                                                         ModelOutput& out) {
  TORCH_CHECK(in.gt.map_points.defined() && in.gt.agent_boxes.defined(),
              "InvDriverModel: perception ground_truth needs the ground-truth scene (input.gt)");
  const GtPerceptionOutput g =
      profiledStage("invd::gt_perception", [&] { return gt_perception(in.gt); });
  out.map_points = g.map_points01;
  out.map_logits = g.map_logits;
  out.agent_logits = g.agent_logits;
  out.agent_boxes = in.gt.agent_boxes;
  out.map.points = g.map_points01;
  out.map.logits = g.map_logits;
  out.map.instance_features = g.map_features;
  out.agents.logits = g.agent_logits;
  out.agents.boxes = in.gt.agent_boxes;
  out.agents.centres01 = g.agent_centres01;
  out.agents.features = g.agent_features;
  return {g.agent_features, g.agent_centres01, g.map_features,
          g.map_centres01,  g.agent_mask,      g.map_mask};
}

ModelOutput InvDriverModelImpl::forward(const ModelInput& in) {
  const auto& c = config_;
  TORCH_CHECK(in.ego_status.dim() == 2, "InvDriverModel: ego_status must be (B, 3)");
  const int64_t b = in.ego_status.size(0);
  TORCH_CHECK(in.ego_status.sizes() == torch::IntArrayRef({b, 3}),
              "InvDriverModel: ego_status must be (B, 3)");
  TORCH_CHECK(in.command.numel() == b, "InvDriverModel: command must be (B)");
  TORCH_CHECK(
      !usesTarget(c) || (in.target.defined() && in.target.sizes() == torch::IntArrayRef({b, 2})),
      "InvDriverModel: target must be (B, 2) for navigation ", c.navigation);
  TORCH_CHECK(!c.route_points || (in.route.defined() && in.route.size(0) == b),
              "InvDriverModel: route_points needs the route input (B, 6, 2)");

  ModelOutput out;
  const SceneQueries q =
      groundTruthPerception(c) ? perceiveGroundTruth(in, out) : perceiveCameras(in, out);
  if (c.trunk_only) return out;
  const auto dtype = q.agent_features.scalar_type();
  auto motion = profiledStage("invd::motion_decoder", [&] {
    return motion_decoder(q.agent_features, q.agent_centres01, q.map_features, q.map_centres01,
                          q.map_mask);
  });
  out.motion = motion.trajectories;
  out.motion_logits = motion.logits;

  // Agent features for planning: the detection feature plus its strongest mode feature.
  auto agent_feat = q.agent_features + std::get<0>(motion.mode_features.max(2));
  const auto target = usesTarget(c) ? in.target.to(dtype) : torch::Tensor();
  const auto route = c.route_points ? in.route.to(dtype) : torch::Tensor();
  auto status = in.ego_status.to(dtype);
  if (!c.ego_accel)  // speed and yaw rate only (InvDriverConfig::ego_accel)
    status = status * torch::tensor({1.0, 0.0, 1.0}, status.options());
  out.plan = profiledStage("invd::planning_head", [&] {
    return planning_head(status, target, route, agent_feat, q.agent_centres01, q.map_features,
                         q.map_centres01, q.agent_mask, q.map_mask);
  });
  auto mode = usesCommand(c) ? in.command.to(torch::kLong) : torch::zeros({b}, torch::kLong);
  mode = mode.to(out.plan.device()).view({b, 1, 1, 1}).expand({b, 1, c.plan_points, 2});
  out.plan_chosen = out.plan.gather(1, mode).squeeze(1);
  return out;
}

void InvDriverModelImpl::setReferenceKernels(bool reference) {
  for (const auto& m : modules())
    if (auto* kernels = dynamic_cast<FastKernelSwitch*>(m.get()))
      kernels->setFastKernels(!reference);
}

int64_t parameterCount(const torch::nn::Module& m) {
  int64_t n = 0;
  for (const auto& p : m.parameters()) n += p.numel();
  return n;
}

ModelInput randomInput(const InvDriverConfig& c, int64_t batch) {
  ModelInput in;
  in.ego_status = torch::zeros({batch, 3});
  in.command = torch::full({batch}, 2, torch::kLong);
  in.target = torch::zeros({batch, 2});
  in.route = torch::zeros({batch, kRouteAheadPoints, 2});
  if (groundTruthPerception(c)) {  // a random scene: positions in range, some slots empty
    const BevRange r = BevRange::of(c);
    in.gt.map_points = r.denormalize(torch::rand({batch, c.map_instances, c.map_points, 2}));
    in.gt.map_labels = torch::randint(-1, c.map_classes, {batch, c.map_instances}, torch::kLong);
    in.gt.agent_boxes = torch::randn({batch, c.agent_queries, kBoxCode});
    in.gt.agent_boxes.narrow(2, 0, 2).copy_(
        r.denormalize(torch::rand({batch, c.agent_queries, 2})));
    in.gt.agent_labels =
        torch::randint(-1, c.agent_classes, {batch, c.agent_queries}, torch::kLong);
    return in;
  }
  in.images = torch::randn({batch, c.num_cameras, 3, c.image_height, c.image_width});
  const CameraRig rig = CameraRig::nuscenes(c.image_width, c.image_height);
  auto k = torch::zeros({c.num_cameras, 3, 3});
  auto t = torch::zeros({c.num_cameras, 4, 4});
  for (int i = 0; i < c.num_cameras; ++i) {
    const Camera& cam = rig.cameras[size_t(i) % rig.cameras.size()];
    const Eigen::Matrix3d kk = cam.K();
    const Eigen::Matrix4d tt = cam.egoToCamera();
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) k[i][r][q] = kk(r, q);
    for (int r = 0; r < 4; ++r)
      for (int q = 0; q < 4; ++q) t[i][r][q] = tt(r, q);
  }
  in.intrinsics = k.unsqueeze(0).expand({batch, -1, -1, -1}).contiguous();
  in.extrinsics = t.unsqueeze(0).expand({batch, -1, -1, -1}).contiguous();
  return in;
}

namespace {
constexpr const char* kConfigKey = "invd_config";
}

void saveCheckpoint(const std::string& path, InvDriverModel& model) {
  torch::serialize::OutputArchive archive;
  model->save(archive);
  archive.write(kConfigKey, c10::IValue(toJsonString(model->config())));
  archive.save_to(path);
}

InvDriverConfig readCheckpointConfig(const std::string& path) {
  torch::serialize::InputArchive archive;
  archive.load_from(path);
  c10::IValue v;
  if (!archive.try_read(kConfigKey, v) || !v.isString())
    throw std::runtime_error("checkpoint " + path + " carries no InVDriver config");
  InvDriverConfig c = fromJsonString(v.toStringRef());
  // Written before the key existed: trained with the lift that samples at the image's edges.
  if (!nlohmann::json::parse(v.toStringRef()).contains("lift_registration"))
    c.lift_registration = "edges";
  return c;
}

void loadCheckpoint(const std::string& path, InvDriverModel& model) {
  const InvDriverConfig trained = readCheckpointConfig(path);
  const auto diff = architectureMismatches(trained, model->config());
  if (!diff.empty()) {
    std::ostringstream msg;
    msg << "checkpoint " << path << " was trained with a different architecture (checkpoint vs "
        << "model):";
    for (const auto& d : diff) msg << "\n  " << d;
    throw std::runtime_error(msg.str());
  }
  torch::serialize::InputArchive archive;
  archive.load_from(path);
  model->load(archive);
}

void rewriteCheckpointConfig(const std::string& in, const InvDriverConfig& config,
                             const std::string& out) {
  const auto diff = architectureMismatches(readCheckpointConfig(in), config);
  if (!diff.empty()) {
    std::string msg = "checkpoint " + in + ": the new config changes the architecture:";
    for (const auto& d : diff) msg += "\n  " + d;
    throw std::invalid_argument(msg);
  }
  InvDriverModel model(config);
  loadCheckpoint(in, model);
  const std::string tmp = out + ".tmp";
  saveCheckpoint(tmp, model);
  std::filesystem::rename(tmp, out);
}

namespace {

// Reads what `archive` holds of `module`'s own parameters and buffers, then its children's.
void loadPresent(torch::nn::Module& module, torch::serialize::InputArchive& archive,
                 const std::string& prefix, std::vector<std::string>& missing) {
  torch::NoGradGuard no_grad;
  auto copy = [&](const std::string& name, torch::Tensor& dst, bool buffer) {
    torch::Tensor src;
    if (!archive.try_read(name, src, buffer)) {
      missing.push_back(prefix + name);
      return;
    }
    if (src.sizes() != dst.sizes())
      throw std::runtime_error("checkpoint tensor " + prefix + name + " has another shape");
    dst.copy_(src);
  };
  for (auto& p : module.named_parameters(false)) copy(p.key(), p.value(), false);
  for (auto& b : module.named_buffers(false)) copy(b.key(), b.value(), true);
  for (auto& child : module.named_children()) {
    torch::serialize::InputArchive sub;
    if (archive.try_read(child.key(), sub)) {
      loadPresent(*child.value(), sub, prefix + child.key() + ".", missing);
    } else {
      for (auto& p : child.value()->named_parameters(true))
        missing.push_back(prefix + child.key() + "." + p.key());
    }
  }
}

}  // namespace

void initPlanPrior(const std::string& ego_mlp_path, InvDriverModel& model) {
  auto& head = *model->planning_head;
  if (head.prior.is_empty())
    throw std::runtime_error("initPlanPrior: the model has no plan prior (plan_prior: false)");
  const EgoMlpConfig want = planPriorConfig(model->config());
  EgoMlp mlp = loadEgoMlp(ego_mlp_path);
  const EgoMlpConfig got = mlp->config();
  if (toJson(got) != toJson(want))
    throw std::runtime_error(ego_mlp_path + ": an ego-MLP of config " + toJson(got).dump() +
                             ", the plan prior needs " + toJson(want).dump());
  torch::NoGradGuard no_grad;
  auto dst = head.prior->named_parameters();
  for (const auto& kv : mlp->named_parameters()) dst[kv.key()].copy_(kv.value());
  for (auto& p : head.head->fc2->parameters()) p.zero_();
}

std::vector<std::string> initFromCheckpoint(const std::string& path, InvDriverModel& model) {
  InvDriverConfig trained = readCheckpointConfig(path);
  trained.navigation = model->config().navigation;
  trained.ego_status = model->config().ego_status;
  trained.route_points = model->config().route_points;
  trained.route_frame = model->config().route_frame;  // fine-tuning learns the new frame
  trained.plan_prior = model->config().plan_prior;
  trained.temporal_bev = model->config().temporal_bev;  // the fusion starts as the identity
  const auto diff = architectureMismatches(trained, model->config());
  if (!diff.empty()) {
    std::ostringstream msg;
    msg << "checkpoint " << path << " differs from the model in more than its inputs:";
    for (const auto& d : diff) msg << "\n  " << d;
    throw std::runtime_error(msg.str());
  }
  torch::serialize::InputArchive archive;
  archive.load_from(path);
  std::vector<std::string> missing;
  loadPresent(*model, archive, "", missing);
  return missing;
}

}  // namespace invd
