#include "planner/invdriver/model/config.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace invd {
namespace {

// clang-format off
// Fields that change parameters, shapes or the meaning of outputs (checked on checkpoint load).
#define INVD_ARCH_FIELDS(X)                                                                    \
  X(embed_dim) X(num_heads) X(ffn_dim) X(num_cameras) X(backbone_channels) X(backbone_blocks) \
  X(bev_size_x) X(bev_size_y) X(range_x_min) X(range_x_max) X(range_y_min) X(range_y_max)     \
  X(pillar_heights) X(bev_layers) X(bev_conv_blocks) X(map_instances) X(map_points)           \
  X(map_classes) X(map_layers) X(sampling_points) X(agent_queries) X(agent_classes)           \
  X(det_layers) X(motion_modes) X(motion_points) X(motion_layers) X(plan_modes)               \
  X(plan_points) X(plan_layers) X(perception_intra) X(prediction_intra) X(planning_intra)      \
  X(navigation) X(route_points) X(route_frame) X(ego_status) X(ego_accel) X(plan_prior)        \
  X(plan_prior_anchor) X(perception) X(depth_bins) X(depth_min) X(depth_max) X(bev_heads)         \
  X(agent_queries_from_heatmap) X(agent_mask_score) X(temporal_bev)

// Everything else of InvDriverConfig (attention_mode, profile and loss are handled apart).
#define INVD_OTHER_FIELDS(X) \
  X(dropout) X(image_width) X(image_height) X(plan_dt) X(intra_block_prob) X(plan_prior_frozen) \
  X(lift_registration) X(depth_lift) X(plan_stop_speed) X(trunk_only)

#define INVD_LOSS_FIELDS(X)                                                                    \
  X(map_cls) X(map_pts) X(map_dir) X(det_cls) X(det_box) X(motion_reg) X(motion_cls)          \
  X(plan_l1) X(plan_collision) X(plan_boundary) X(plan_direction) X(match_map_cls)            \
  X(match_map_pts) X(match_det_cls) X(match_det_box) X(focal_alpha) X(focal_gamma)            \
  X(velocity_code_weight) X(score_threshold) X(collision_lateral) X(collision_longitudinal)    \
  X(collision_radius) X(boundary_distance) X(direction_distance) X(direction_min_motion)      \
  X(aux_layers) X(constraint_targets) X(plan_clearance) X(clearance_longitudinal)             \
  X(clearance_lateral) X(depth) X(bev_raster) X(bev_centre) X(bev_box)

#define INVD_NOISE_FIELDS(X) X(position) X(heading) X(miss) X(false_agents) X(map_points) X(seed)
// clang-format on

template <typename T>
void readField(const nlohmann::json& j, const char* key, T* out, const std::string& where) {
  try {
    *out = j.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("InvDriverConfig: bad value for " + where + key + ": " + e.what());
  }
}

template <typename T>
std::string show(const T& v) {
  return nlohmann::json(v).dump();
}

}  // namespace

const char* toString(AttentionMode m) {
  switch (m) {
    case AttentionMode::grouped:
      return "grouped";
    case AttentionMode::dense_masked:
      return "dense_masked";
    case AttentionMode::full:
      return "full";
  }
  return "?";
}

AttentionMode parseAttentionMode(const std::string& s) {
  if (s == "grouped") return AttentionMode::grouped;
  if (s == "dense_masked" || s == "dense-masked") return AttentionMode::dense_masked;
  if (s == "full") return AttentionMode::full;
  throw std::invalid_argument("unknown attention mode '" + s +
                              "' (expected grouped, dense_masked or full)");
}

InvDriverConfig cpuProfile() { return InvDriverConfig{}; }

InvDriverConfig paperProfile() {
  InvDriverConfig c;
  c.profile = "paper";
  c.embed_dim = 256;
  c.num_heads = 8;
  c.ffn_dim = 512;
  c.dropout = 0.1;
  c.image_width = 640;
  c.image_height = 360;
  c.backbone_channels = {64, 128, 256, 512};
  c.backbone_blocks = 2;
  c.bev_size_x = 100;
  c.bev_size_y = 100;
  c.bev_layers = 3;
  c.map_layers = 3;
  c.det_layers = 3;
  c.agent_queries = 300;
  c.sampling_points = 4;
  return c;
}

InvDriverConfig profileByName(const std::string& name) {
  if (name == "cpu") return cpuProfile();
  if (name == "paper") return paperProfile();
  throw std::invalid_argument("unknown InvDriver profile '" + name + "' (expected cpu or paper)");
}

void validate(const InvDriverConfig& c) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("InvDriverConfig: " + what);
  };
  auto positive = [&](const char* name, int v) {
    if (v <= 0) fail(std::string(name) + " must be positive, got " + std::to_string(v));
  };
  auto finite = [&](const char* name, double v) {
    if (!std::isfinite(v)) fail(std::string(name) + " must be a finite number");
  };
  if (c.lift_registration != "centres" && c.lift_registration != "edges")
    fail("lift_registration must be centres or edges, got '" + c.lift_registration + "'");
  finite("dropout", c.dropout);
  finite("plan_dt", c.plan_dt);
  finite("intra_block_prob", c.intra_block_prob);
  finite("range_x_min", c.range_x_min);
  finite("range_x_max", c.range_x_max);
  finite("range_y_min", c.range_y_min);
  finite("range_y_max", c.range_y_max);
  for (double h : c.pillar_heights) finite("pillar_heights[i]", h);
  const LossConfig& l = c.loss;
  for (const auto& [name, v] : std::vector<std::pair<const char*, double>>{
           {"loss.map_cls", l.map_cls},
           {"loss.map_pts", l.map_pts},
           {"loss.map_dir", l.map_dir},
           {"loss.det_cls", l.det_cls},
           {"loss.det_box", l.det_box},
           {"loss.motion_reg", l.motion_reg},
           {"loss.motion_cls", l.motion_cls},
           {"loss.plan_l1", l.plan_l1},
           {"loss.plan_collision", l.plan_collision},
           {"loss.plan_boundary", l.plan_boundary},
           {"loss.plan_direction", l.plan_direction},
           {"loss.match_map_cls", l.match_map_cls},
           {"loss.match_map_pts", l.match_map_pts},
           {"loss.match_det_cls", l.match_det_cls},
           {"loss.match_det_box", l.match_det_box},
           {"loss.focal_alpha", l.focal_alpha},
           {"loss.focal_gamma", l.focal_gamma},
           {"loss.velocity_code_weight", l.velocity_code_weight},
           {"loss.score_threshold", l.score_threshold},
           {"loss.collision_lateral", l.collision_lateral},
           {"loss.collision_longitudinal", l.collision_longitudinal},
           {"loss.collision_radius", l.collision_radius},
           {"loss.boundary_distance", l.boundary_distance},
           {"loss.direction_distance", l.direction_distance},
           {"loss.direction_min_motion", l.direction_min_motion},
           {"loss.plan_clearance", l.plan_clearance},
           {"loss.clearance_longitudinal", l.clearance_longitudinal},
           {"loss.clearance_lateral", l.clearance_lateral},
           {"loss.depth", l.depth},
           {"loss.bev_raster", l.bev_raster},
           {"loss.bev_centre", l.bev_centre},
           {"loss.bev_box", l.bev_box},
           {"plan_stop_speed", c.plan_stop_speed}}) {
    finite(name, v);
    if (v < 0) fail(std::string(name) + " must be >= 0, got " + std::to_string(v));
  }
  for (const auto& [name, v] :
       std::vector<std::pair<const char*, double>>{{"noise.position", c.noise.position},
                                                   {"noise.heading", c.noise.heading},
                                                   {"noise.miss", c.noise.miss},
                                                   {"noise.false_agents", c.noise.false_agents},
                                                   {"noise.map_points", c.noise.map_points}}) {
    finite(name, v);
    if (v < 0) fail(std::string(name) + " must be >= 0, got " + std::to_string(v));
  }
  if (c.noise.miss > 1) fail("noise.miss must be in [0, 1]");
  if (c.perception != "camera" && c.perception != "ground_truth")
    fail("perception must be camera or ground_truth, got '" + c.perception + "'");
  if (c.loss.constraint_targets != "gt" && c.loss.constraint_targets != "pred")
    fail("loss.constraint_targets must be gt or pred, got '" + c.loss.constraint_targets + "'");
  positive("embed_dim", c.embed_dim);
  positive("num_heads", c.num_heads);
  positive("ffn_dim", c.ffn_dim);
  positive("num_cameras", c.num_cameras);
  positive("image_width", c.image_width);
  positive("image_height", c.image_height);
  positive("bev_size_x", c.bev_size_x);
  positive("bev_size_y", c.bev_size_y);
  positive("bev_layers", c.bev_layers);
  positive("map_instances", c.map_instances);
  positive("map_points", c.map_points);
  positive("map_classes", c.map_classes);
  positive("map_layers", c.map_layers);
  positive("sampling_points", c.sampling_points);
  positive("agent_queries", c.agent_queries);
  positive("agent_classes", c.agent_classes);
  positive("det_layers", c.det_layers);
  positive("motion_modes", c.motion_modes);
  positive("motion_points", c.motion_points);
  positive("motion_layers", c.motion_layers);
  positive("plan_modes", c.plan_modes);
  positive("plan_points", c.plan_points);
  positive("plan_layers", c.plan_layers);
  if (c.embed_dim % c.num_heads != 0)
    fail("embed_dim " + std::to_string(c.embed_dim) + " is not a multiple of num_heads " +
         std::to_string(c.num_heads));
  if (c.backbone_channels.empty()) fail("backbone_channels is empty");
  for (int ch : c.backbone_channels) positive("backbone_channels[i]", ch);
  if (c.backbone_blocks < 0 || c.bev_conv_blocks < 0) fail("block counts must be >= 0");
  if (c.pillar_heights.empty()) fail("pillar_heights is empty");
  if (!(c.range_x_max > c.range_x_min) || !(c.range_y_max > c.range_y_min))
    fail("perception range is empty");
  if (c.map_points < 2) fail("map_points must be >= 2");
  if (c.intra_block_prob < 0 || c.intra_block_prob >= 1) fail("intra_block_prob must be in [0, 1)");
  if (c.dropout < 0 || c.dropout >= 1) fail("dropout must be in [0, 1)");
  if (!(c.plan_dt > 0)) fail("plan_dt must be positive");
  if (c.navigation != "command" && c.navigation != "target" && c.navigation != "both")
    fail("navigation must be command, target or both, got '" + c.navigation + "'");
  if (usesCommand(c) && c.plan_modes < 3)
    fail("navigation " + c.navigation + " needs plan_modes >= 3 (one per command), got " +
         std::to_string(c.plan_modes));
  if (c.depth_bins < 0) fail("depth_bins must be >= 0, got " + std::to_string(c.depth_bins));
  finite("depth_min", c.depth_min);
  finite("depth_max", c.depth_max);
  if (c.depth_bins > 0 && !(c.depth_min >= 0 && c.depth_max > c.depth_min))
    fail("depth_min and depth_max must satisfy 0 <= depth_min < depth_max");
  if (c.depth_bins > 0 && c.backbone_channels.size() < 3)
    fail("depth_bins needs a backbone with a stride-8 level (3 or more backbone_channels)");
  if ((c.depth_lift || c.loss.depth > 0) && (c.depth_bins == 0 || groundTruthPerception(c)))
    fail("depth_lift and loss.depth need depth_bins > 0 and perception camera");
  const bool dense_loss = c.loss.bev_raster > 0 || c.loss.bev_centre > 0 || c.loss.bev_box > 0;
  if ((dense_loss || c.trunk_only) && (!c.bev_heads || groundTruthPerception(c)))
    fail(
        "loss.bev_raster, loss.bev_centre, loss.bev_box and trunk_only need bev_heads: true "
        "and perception camera");
  if (c.temporal_bev && groundTruthPerception(c)) fail("temporal_bev needs perception camera");
  if (c.agent_queries_from_heatmap && (!c.bev_heads || groundTruthPerception(c)))
    fail("agent_queries_from_heatmap needs bev_heads: true and perception camera");
  if (c.agent_mask_score < 0 || c.agent_mask_score >= 1 ||
      (c.agent_mask_score > 0 && !c.agent_queries_from_heatmap))
    fail("agent_mask_score must be in [0, 1) and needs agent_queries_from_heatmap, got " +
         std::to_string(c.agent_mask_score));
  if (c.route_frame && (!c.route_points || c.plan_prior))
    fail("route_frame needs route_points: true and no plan_prior (it plans in the ego frame)");
  if ((c.plan_prior_anchor || c.plan_prior_frozen) && !c.plan_prior)
    fail("plan_prior_anchor and plan_prior_frozen need plan_prior: true");
  if (c.plan_prior && usesCommand(c) && c.plan_modes != 3)
    fail("plan_prior with the command needs plan_modes 3 (right, left, straight), got " +
         std::to_string(c.plan_modes));
}

bool usesCommand(const InvDriverConfig& c) { return c.navigation != "target"; }
bool usesTarget(const InvDriverConfig& c) { return c.navigation != "command"; }
bool groundTruthPerception(const InvDriverConfig& c) { return c.perception == "ground_truth"; }
int64_t planMode(const InvDriverConfig& c, int64_t command) { return usesCommand(c) ? command : 0; }

nlohmann::json toJson(const InvDriverConfig& c) {
  nlohmann::json j;
  j["profile"] = c.profile;
#define INVD_PUT(f) j[#f] = c.f;
  INVD_ARCH_FIELDS(INVD_PUT)
  INVD_OTHER_FIELDS(INVD_PUT)
#undef INVD_PUT
  j["attention_mode"] = toString(c.attention_mode);
  nlohmann::json l;
#define INVD_PUT(f) l[#f] = c.loss.f;
  INVD_LOSS_FIELDS(INVD_PUT)
#undef INVD_PUT
  j["loss"] = l;
  nlohmann::json n;
#define INVD_PUT(f) n[#f] = c.noise.f;
  INVD_NOISE_FIELDS(INVD_PUT)
#undef INVD_PUT
  j["noise"] = n;
  return j;
}

InvDriverConfig fromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("InvDriverConfig: JSON is not an object");
  InvDriverConfig c;
  if (j.contains("profile")) {
    std::string p;
    readField(j, "profile", &p, "");
    c = profileByName(p);
  }
  std::set<std::string> known = {"profile", "attention_mode", "loss", "noise"};
#define INVD_GET(f) \
  known.insert(#f); \
  if (j.contains(#f)) readField(j, #f, &c.f, "");
  INVD_ARCH_FIELDS(INVD_GET)
  INVD_OTHER_FIELDS(INVD_GET)
#undef INVD_GET
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key()))
      throw std::invalid_argument("InvDriverConfig: unknown key '" + it.key() + "'");
  if (j.contains("attention_mode")) {
    std::string m;
    readField(j, "attention_mode", &m, "");
    c.attention_mode = parseAttentionMode(m);
  }
  if (j.contains("loss")) {
    const nlohmann::json& l = j.at("loss");
    if (!l.is_object()) throw std::invalid_argument("InvDriverConfig: loss is not an object");
    std::set<std::string> known_loss;
#define INVD_GET(f)      \
  known_loss.insert(#f); \
  if (l.contains(#f)) readField(l, #f, &c.loss.f, "loss.");
    INVD_LOSS_FIELDS(INVD_GET)
#undef INVD_GET
    for (auto it = l.begin(); it != l.end(); ++it)
      if (!known_loss.count(it.key()))
        throw std::invalid_argument("InvDriverConfig: unknown key 'loss." + it.key() + "'");
  }
  if (j.contains("noise")) {
    const nlohmann::json& n = j.at("noise");
    if (!n.is_object()) throw std::invalid_argument("InvDriverConfig: noise is not an object");
    std::set<std::string> known_noise;
#define INVD_GET(f)       \
  known_noise.insert(#f); \
  if (n.contains(#f)) readField(n, #f, &c.noise.f, "noise.");
    INVD_NOISE_FIELDS(INVD_GET)
#undef INVD_GET
    for (auto it = n.begin(); it != n.end(); ++it)
      if (!known_noise.count(it.key()))
        throw std::invalid_argument("InvDriverConfig: unknown key 'noise." + it.key() + "'");
  }
  validate(c);
  return c;
}

std::string toJsonString(const InvDriverConfig& c) { return toJson(c).dump(2); }

InvDriverConfig fromJsonString(const std::string& s) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(s);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("InvDriverConfig: invalid JSON: ") + e.what());
  }
  return fromJson(j);
}

std::vector<std::string> architectureMismatches(const InvDriverConfig& a,
                                                const InvDriverConfig& b) {
  std::vector<std::string> out;
#define INVD_CMP(f) \
  if (a.f != b.f) out.push_back(std::string(#f) + ": " + show(a.f) + " vs " + show(b.f));
  INVD_ARCH_FIELDS(INVD_CMP)
#undef INVD_CMP
  // grouped and dense_masked are the same function; full is a different model.
  const bool fa = a.attention_mode == AttentionMode::full;
  const bool fb = b.attention_mode == AttentionMode::full;
  if (fa != fb)
    out.push_back(std::string("attention_mode: ") + toString(a.attention_mode) + " vs " +
                  toString(b.attention_mode));
  return out;
}

}  // namespace invd
