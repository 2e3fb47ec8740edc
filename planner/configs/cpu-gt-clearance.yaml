# cpu-gt.yaml with the size-aware clearance constraint on (loss.plan_clearance, config.h): the
# plan pays for coming within 2 m of an agent box ahead, which VAD's collision term, blind to
# agents whose centre is over 3 m away, never charges before two cars touch. DAgger rounds
# from round 5 of dagger-gt-clearance.yaml train with it.
profile: cpu
perception: ground_truth
map_layers: 2
plan_layers: 2
navigation: both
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
