# The camera InVDriver on the shared trunk: trunk.yaml's perception (depth head, depth-weighted
# lift, dense heads) with map and agent decoders, and the prediction and planning of the shipped
# ground-truth model (cpu-gt-route-frame.yaml's keys: route ahead, plan in the route's frame,
# committed stops). It starts from both checkpoints (`invdrive train --init-parts
# planner/weights/trunk/trunk.pt,planner/weights/gt/invdriver-gt.pt`), trains its decoders,
# motion and plan on the trunk's cached BEV features (`--bev-cache`, `invdrive cache-features`;
# the trunk's losses are off, its weights stay), then fine-tunes the whole model briefly. Its
# agent queries start at the peaks of the trunk's centre heatmap (agent_queries_from_heatmap), and
# motion and plan attend to those that score 0.1 or more, as the ground-truth model attended to
# the scene's agents only.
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
loss:
  plan_clearance: 1.0
