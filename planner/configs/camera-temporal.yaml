# camera.yaml with the temporal BEV input (temporal_bev, model/temporal_fusion.h): the previous
# planning tick's trunk features, moved into the current ego frame by dead reckoning, are fused
# with the current ones before the map and agent decoders, so that the decoders can see whether
# the lead moves. It starts from a camera.yaml checkpoint (the fusion starts as the identity) and
# trains on the trunk's cached BEV features only (the cache holds every previous keyframe's).
# The boxes' velocity is what the temporal input adds, so its L1 weighs as much as the position's
# (VAD's code weight is 0.2).
profile: cpu
depth_bins: 40
depth_min: 1.0
depth_max: 41.0
depth_lift: true
bev_heads: true
agent_queries_from_heatmap: true
agent_mask_score: 0.1
map_layers: 2
plan_layers: 2
navigation: both
route_points: true
route_frame: true
ego_status: true
ego_accel: false
plan_stop_speed: 0.4
temporal_bev: true
loss:
  plan_clearance: 1.0
  velocity_code_weight: 1.0
