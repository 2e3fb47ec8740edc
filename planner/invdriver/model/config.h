// InVDriver's configuration: every size, switch and loss weight as plain structs with the `cpu`
// profile's defaults (MODEL.md "Sizes"), the `paper` profile, and JSON for checkpoints. No torch.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace invd {

// How the added intra-instance self-attention layers attend (MODEL.md "The intra-instance
// attention switch"). grouped and dense_masked compute the same function.
enum class AttentionMode { grouped, dense_masked, full };

const char* toString(AttentionMode m);
// "grouped", "dense_masked" (or "dense-masked"), "full". Throws std::invalid_argument otherwise.
AttentionMode parseAttentionMode(const std::string& s);

// VAD's loss weights and the planning constraints' thresholds (MODEL.md "Losses").
struct LossConfig {
  double map_cls = 2.0;
  double map_pts = 1.0;
  double map_dir = 0.005;
  double det_cls = 2.0;
  double det_box = 0.25;
  double motion_reg = 0.2;
  double motion_cls = 0.2;
  double plan_l1 = 1.0;
  double plan_collision = 1.0;
  double plan_boundary = 1.0;
  double plan_direction = 0.5;
  // Hungarian matching costs (VAD: map focal 2.0 + ordered point L1 1.0; agents focal 2.0 +
  // box L1 0.25).
  double match_map_cls = 2.0;
  double match_map_pts = 1.0;
  double match_det_cls = 2.0;
  double match_det_box = 0.25;
  double focal_alpha = 0.25;
  double focal_gamma = 2.0;
  double velocity_code_weight = 0.2;  // box L1 weight of vx, vy (VAD's code weights)
  // Planning constraints (VAD's values; ego frame x forward, so lateral is y).
  double score_threshold = 0.5;         // agents / map elements taken into account
  double collision_lateral = 1.5;       // m, on |dy|
  double collision_longitudinal = 3.0;  // m, on |dx|
  double collision_radius = 3.0;        // m, agents farther than this at step t are ignored
  double boundary_distance = 1.0;       // m
  double direction_distance = 2.0;      // m, divider point farther than this: no loss
  double direction_min_motion = 1.0;    // m, ego moving less than this: no loss
  // A clearance constraint that knows the boxes (InvDrive's, not VAD's; weight 0 = off): at each
  // step, how deep the ego box, grown by the margins, overlaps an agent box ahead of it (the
  // smaller overlap along the ego's two axes). VAD's collision term above skips agents whose
  // centre is farther than collision_radius, 3 m, so for two cars 4-4.5 m long it acts only once
  // they overlap, and a plan that creeps into a stopped lead costs nothing until it touches.
  double plan_clearance = 0.0;
  double clearance_longitudinal = 2.0;  // m, gap to an agent ahead (idm keeps 3 m standing)
  double clearance_lateral = 0.3;       // m
  // What the constraints read: the ground-truth agent boxes, futures, boundaries and dividers of
  // the sample (gt; they act from the first step, whatever perception has learnt), or the
  // model's own detections and map above score_threshold (pred, VAD's choice).
  std::string constraint_targets = "gt";
  // Deep supervision as in VAD/MapTR (which do it): the map and detection losses also on every
  // earlier decoder layer's outputs (summed into "aux_map" and "aux_det"). Off by default so that
  // runs started before it existed resume unchanged.
  bool aux_layers = false;
  // Cross-entropy of the depth head's bins against the renderer's depth (depth_bins > 0).
  double depth = 0.0;
  // The dense BEV heads (bev_heads): balanced cross-entropy of the rasters, CenterNet's focal
  // loss of the centre heatmap, L1 of the boxes at the centres.
  double bev_raster = 0.0;
  double bev_centre = 0.0;
  double bev_box = 0.0;
};

// Seeded perception error for perception: ground_truth (off when every value is 0): what the
// planner is told differs from the scene by position and heading jitter (Gaussian standard
// deviations), missed agents, false agents and map point jitter. The same seed, sample and
// values give the same noisy input (planner/perception_noise.h).
struct PerceptionNoiseConfig {
  double position = 0;      // m, per agent centre axis
  double heading = 0;       // rad, per agent
  double miss = 0;          // probability an agent is left out
  double false_agents = 0;  // mean count of invented agents per sample (Poisson)
  double map_points = 0;    // m, per map point axis
  int seed = 0;
};

struct InvDriverConfig {
  std::string profile = "cpu";

  // Where the map and agent queries come from: "camera" (the paper's system: six images ->
  // backbone -> BEV -> map and agent decoders) or "ground_truth" (a privileged planner: the
  // sample's map polylines and agent boxes are encoded as the queries; no backbone, no BEV;
  // prediction and planning unchanged). MODEL.md "Perception modes".
  std::string perception = "camera";
  PerceptionNoiseConfig noise;  // ground_truth only

  // Transformer widths.
  int embed_dim = 64;
  int num_heads = 4;
  int ffn_dim = 128;
  double dropout = 0.0;

  // Cameras and images (model input size; intrinsics are in pixels of this size).
  int num_cameras = 6;
  int image_width = 176;
  int image_height = 99;
  std::vector<int> backbone_channels = {16, 32, 64, 128};  // one stride-2 stage each: stride 16
  int backbone_blocks = 1;                                 // residual blocks per stage

  // BEV grid over the perception range (ego frame, metres). Rows run along y, columns along x.
  int bev_size_x = 50;
  int bev_size_y = 25;
  double range_x_min = -30, range_x_max = 30;
  double range_y_min = -15, range_y_max = 15;
  std::vector<double> pillar_heights = {0.0, 0.5, 1.0, 1.5, 2.0};
  // Where the lift samples a projected pixel on the stride-16 feature map: "centres" (feature
  // (i, j) is centred on image pixel (16 i, 16 j), as four 3x3 stride-2 convolutions with
  // padding 1 make it), or "edges" (the pixel's share of the image width and height, which is
  // half a stride off and stretches the 7 rows' 112 px over the image's 99). Checkpoints written
  // before this key existed were trained with "edges" and are read with it.
  std::string lift_registration = "centres";
  // A depth head (BEVDepth's bins) on the backbone's stride-8 level: per feature cell, a
  // distribution over depth_bins bins of equal width in [depth_min, depth_max] metres along the
  // camera axis, the last bin also holding every farther surface and the sky; 0 builds no head.
  int depth_bins = 0;
  double depth_min = 1.0, depth_max = 41.0;
  // With depth_bins: the lift weights each pillar point by depth_bins times the predicted
  // probability of its own depth along its camera ray, so that what a cell receives depends on
  // where the image sees a surface (a uniform prediction leaves the lift as it was).
  bool depth_lift = false;
  // Dense heads on the BEV (model/bev_heads.h): rasters of drivable area, dividers, boundaries,
  // crossings, vehicles and pedestrians, and a centre heatmap with boxes (planner/bev_raster.h).
  bool bev_heads = false;
  // Training and evaluating the shared trunk alone: the forward stops after the BEV heads (no
  // map or agent decoders, motion or plan) and the losses are the depth and dense terms.
  bool trunk_only = false;
  int bev_layers = 1;
  int bev_conv_blocks = 2;  // residual 3x3 conv blocks of BEV refinement per layer
  // The previous planning tick's BEV features (ModelInput::bev_prev, within kMaxTemporalGap),
  // moved into the current ego frame by dead reckoning (model/ego_motion.h), are fused with the
  // current ones before the map and agent decoders (model/temporal_fusion.h): one frame shows
  // where the lead is, not whether it stops. Camera perception only.
  bool temporal_bev = false;

  // Map decoder: M_I instances x M_P points.
  int map_instances = 100;
  int map_points = 20;
  int map_classes = 3;  // divider, ped_crossing, boundary
  int map_layers = 2;
  int sampling_points = 4;  // learned offsets per head in BEV sampling cross-attention

  // Agents: N_O detection queries, N_I modes x N_P future points.
  int agent_queries = 50;
  int agent_classes = 6;  // car, truck, bus, bicycle, motorcycle, pedestrian
  int det_layers = 2;
  // With bev_heads: the agent queries start at the N_O strongest peaks of the centre heatmap
  // (TransFusion's query initialisation: 3x3 local maxima, the cell's box offset added), their
  // content the BEV feature and score there, their positional embedding from that point; else
  // they are learned (DETR's).
  bool agent_queries_from_heatmap = false;
  // With agent_queries_from_heatmap: motion and plan attend only to the queries whose heatmap
  // score is at least this (an empty scene attends uniformly, as with ground-truth perception's
  // masks); 0 attends to all. CenterPoint's score threshold is 0.1.
  double agent_mask_score = 0;
  int motion_modes = 5;
  int motion_points = 6;
  int motion_layers = 1;

  // Planning: K_I modes (commands right, left, straight) x K_P points.
  int plan_modes = 3;
  int plan_points = 6;
  int plan_layers = 1;
  double plan_dt = 0.5;
  // Decoding (not architecture): a plan whose mean speed over its first second is below this
  // (m/s) commits to stopping (Plan::stop), as TransFuser's controller brakes below 0.4 m/s of
  // desired speed; 0 = never. Without it a plan that keeps a few centimetres of motion creeps,
  // replanned every 0.5 s, into a stopped lead.
  double plan_stop_speed = 0.0;
  // Route guidance the planning head reads: "command" (the three-way command picks the mode),
  // "target" (the route point kTargetDistance ahead, ego frame, enters the ego query; mode 0 is
  // the plan), or "both" (the target point enters the query and the command picks the mode).
  std::string navigation = "command";
  // The route ahead (sim/world/route_ahead.h: six route points 5 m apart, the last at the
  // target's 30 m) enters the ego query, so that the plan can follow a bend or a ring that the
  // one target point skips. Independent of `navigation`; not read by the plan prior.
  bool route_points = false;
  // With route_points: the planning head's outputs are the plan in the route's frame (arc length
  // along the route ahead, offset to its left; model/route_frame.h), not ego-frame positions, so
  // that a plan of zero offset keeps to the route's lane through a turn or a ring.
  bool route_frame = false;
  bool ego_status = true;  // speed, acceleration and yaw rate enter the ego query
  // With ego_status: the acceleration enters too. Off, it reads as 0: in the expert's data the
  // ego already brakes when the expert slows for a lead, so the plan learns to copy its own
  // acceleration instead of reading the lead, and in closed loop it never starts braking.
  bool ego_accel = true;
  // A plan prior: an ego-MLP (EgoMlpConfig's defaults, reading the ego status when ego_status,
  // the command as each mode's one-hot and the target point when navigation uses it) gives
  // every mode a trajectory, and the decoder's output is added to it as a scene-dependent
  // correction. Initialised from a trained ego-MLP checkpoint (initPlanPrior).
  bool plan_prior = false;
  // With plan_prior: the point queries' positional encodings sit at the prior's points instead
  // of the ego origin, so that each point's cross-attention looks where that point would be.
  bool plan_prior_anchor = false;
  // With plan_prior: the prior is not trained further (its plan is detached), so the plan loss
  // trains the scene's correction alone.
  bool plan_prior_frozen = false;

  // Intra-instance self-attention.
  AttentionMode attention_mode = AttentionMode::grouped;
  bool perception_intra = true;
  bool prediction_intra = true;
  bool planning_intra = true;
  double intra_block_prob = 0.0;  // training only: random share of within-instance pairs blocked

  LossConfig loss;
};

InvDriverConfig cpuProfile();
InvDriverConfig paperProfile();
// "cpu" or "paper"; throws std::invalid_argument otherwise.
InvDriverConfig profileByName(const std::string& name);

// Throws std::invalid_argument naming the first inconsistent value.
void validate(const InvDriverConfig& c);

// Whether the command selects the plan mode / the target point enters the planning head.
bool usesCommand(const InvDriverConfig& c);
bool usesTarget(const InvDriverConfig& c);
// perception: ground_truth.
bool groundTruthPerception(const InvDriverConfig& c);
// The plan mode that is the plan for a command (Command's order): the command itself, or 0 when
// the navigation input is the target point alone.
int64_t planMode(const InvDriverConfig& c, int64_t command);

// Nested keys mirror the field names ("loss": {...}); fromJson starts from the cpu profile (or the
// profile named by "profile"), overrides the keys present and rejects unknown keys.
nlohmann::json toJson(const InvDriverConfig& c);
InvDriverConfig fromJson(const nlohmann::json& j);
std::string toJsonString(const InvDriverConfig& c);
InvDriverConfig fromJsonString(const std::string& s);

// Fields that change the parameter set or tensor shapes and differ between a and b, as
// "name: a vs b". Empty when a checkpoint trained with a can be loaded into a model built with b.
std::vector<std::string> architectureMismatches(const InvDriverConfig& a, const InvDriverConfig& b);

}  // namespace invd
