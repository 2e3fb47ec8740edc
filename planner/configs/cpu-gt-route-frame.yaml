# cpu-gt-route.yaml with the plan in the route's frame (route_frame, model/route_frame.h): the
# planning head outputs arc length along the route ahead and the offset to its left, so that a
# plan of zero offset keeps to the route's lane through turns and rings. dagger-gt-route-frame.yaml
# fine-tunes it from round 5; the shipped gt/invdriver-gt.pt has this config (its decoding's
# plan_stop_speed written in afterwards by `invdrive checkpoint-config`).
profile: cpu
perception: ground_truth
map_layers: 2
plan_layers: 2
navigation: both
route_points: true
route_frame: true
ego_status: true
ego_accel: false
plan_stop_speed: 0.4  # a plan below 0.4 m/s over its first second commits to a stop (TransFuser's)
loss:
  plan_clearance: 1.0
noise:
  position: 0.0
  heading: 0.0
  miss: 0.0
  false_agents: 0.0
  map_points: 0.0
  seed: 0
