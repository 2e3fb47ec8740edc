# The `cpu` profile with both navigation inputs and the plan prior: an ego-MLP reading the ego
# status, the command and the target point gives each mode a trajectory, and the decoder adds the
# scene's correction (`plan_prior`, planner/invdriver/model/config.h). Fine-tune from a checkpoint
# with `invdrive train --init W --prior-from EGO_MLP.pt`; every other key is the profile's
# (planner/configs/cpu.yaml lists them).
profile: cpu
navigation: both
plan_prior: true
