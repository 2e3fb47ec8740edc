# The `cpu` profile with the target point alone: the route point 30 m ahead (ego frame) enters the
# planning head's ego query, the command is not read and mode 0 is the plan. Every other key is
# the profile's (planner/configs/cpu.yaml lists them).
profile: cpu
navigation: target
