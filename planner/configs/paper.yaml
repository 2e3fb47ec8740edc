# InVDriver, `paper` profile (MODEL.md "Sizes"): VAD-Tiny-like sizes for a GPU machine.
# Keys mirror InvDriverConfig (planner/invdriver/model/config.h); every key is listed with its value.
profile: paper
embed_dim: 256                  # transformer width d
num_heads: 8
ffn_dim: 512
dropout: 0.1
num_cameras: 6
image_width: 640                # model input; intrinsics are scaled to it
image_height: 360
backbone_channels: [64, 128, 256, 512]  # one stride-2 stage each (stride 16)
backbone_blocks: 2              # residual blocks per stage
bev_size_x: 100                 # BEV columns along x (forward)
bev_size_y: 100                 # BEV rows along y (left)
range_x_min: -30.0              # perception range, ego frame, metres
range_x_max: 30.0
range_y_min: -15.0
range_y_max: 15.0
pillar_heights: [0.0, 0.5, 1.0, 1.5, 2.0]  # reference heights lifted per BEV cell (m)
bev_layers: 3
bev_conv_blocks: 2              # convolutional BEV refinement per layer
map_instances: 100              # M_I
map_points: 20                  # M_P
map_classes: 3                  # divider, ped_crossing, boundary
map_layers: 3
sampling_points: 4              # learned offsets per head, BEV sampling cross-attention
agent_queries: 300              # N_O
agent_classes: 6                # car, truck, bus, bicycle, motorcycle, pedestrian
det_layers: 3
motion_modes: 5                 # N_I
motion_points: 6                # N_P (0.5 s apart)
motion_layers: 1
plan_modes: 3                   # K_I: commands right, left, straight (VAD order)
plan_points: 6                  # K_P
plan_layers: 1
plan_dt: 0.5
attention_mode: grouped         # grouped | dense_masked | full (the paper's unmasked ablation)
perception_intra: true          # the added intra-instance layers, per module (Table 2)
prediction_intra: true
planning_intra: true
intra_block_prob: 0.0           # training only: random share of within-instance pairs blocked
loss:
  boundary_distance: 1.0        # m
  collision_lateral: 1.5        # m, on |dy| (x is forward here)
  collision_longitudinal: 3.0   # m, on |dx|
  collision_radius: 3.0         # m, agents farther at step t are ignored
  det_box: 0.25
  det_cls: 2.0
  direction_distance: 2.0       # m, divider point farther: no loss
  direction_min_motion: 1.0     # m, ego moving less: no loss
  focal_alpha: 0.25             # sigmoid focal loss
  focal_gamma: 2.0
  map_cls: 2.0                  # VAD's loss weights
  map_dir: 0.005
  map_pts: 1.0
  match_det_box: 0.25
  match_det_cls: 2.0
  match_map_cls: 2.0            # Hungarian matching costs
  match_map_pts: 1.0
  motion_cls: 0.2
  motion_reg: 0.2
  plan_boundary: 1.0
  plan_collision: 1.0
  plan_direction: 0.5
  plan_l1: 1.0
  score_threshold: 0.5          # planning constraints: predictions used
  velocity_code_weight: 0.2     # box L1 weight of vx, vy
