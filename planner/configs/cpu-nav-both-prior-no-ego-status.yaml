# cpu-nav-both-prior.yaml without the ego status: speed, acceleration and yaw rate enter neither
# the planning head nor its plan prior, so the plan must come from the cameras, the command and
# the target point (the closed-loop ego-status ablation of the InVDriver-that-drives issue).
# Every other key is the profile's (planner/configs/cpu.yaml lists them).
profile: cpu
navigation: both
plan_prior: true
ego_status: false
