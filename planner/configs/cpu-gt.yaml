# InVDriver on ground-truth perception (MODEL.md "Perception modes"; issue "InVDriver on
# ground-truth perception"): the sample's map polylines and agent boxes become the map and agent
# queries (no backbone, no BEV); prediction and planning are InVDriver's own. A privileged
# planner: in closed loop it reads the ground-truth scene and its results say so. Unset keys take
# the cpu profile's values (cpu.yaml lists them all).
profile: cpu
perception: ground_truth
map_layers: 2                   # intra-instance refinement layers of the map point queries
plan_layers: 2
navigation: both                # the route target point enters the ego query, the command picks the mode
ego_status: true                # the ego's speed is a fair input here (PlanT reads it)
ego_accel: false                # but not its acceleration: a copycat cue (config.h, ego_accel)
noise:                          # seeded perception error, off (all 0)
  position: 0.0                 # m, per agent centre axis (Gaussian sigma)
  heading: 0.0                  # rad
  miss: 0.0                     # probability an agent is left out
  false_agents: 0.0             # mean invented agents per sample
  map_points: 0.0               # m, per map point axis
  seed: 0
