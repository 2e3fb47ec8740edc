# cpu-gt-clearance.yaml with the route ahead in the ego query (route_points, config.h): six route
# points 5 m apart up to the 30 m target, so that the plan sees a bend, a ring or a turn that the
# one target point skips. dagger-gt-route.yaml fine-tunes the shipped checkpoint with it (the
# route enters at zero, so round 0 starts as that checkpoint).
profile: cpu
perception: ground_truth
map_layers: 2
plan_layers: 2
navigation: both
route_points: true
ego_status: true
ego_accel: false
loss:
  plan_clearance: 1.0
noise:
  position: 0.0
  heading: 0.0
  miss: 0.0
  false_agents: 0.0
  map_points: 0.0
  seed: 0
