# The `cpu` profile with both navigation inputs: the route point 30 m ahead (ego frame) enters the
# planning head's ego query and the three-way command picks the plan's mode. Every other key is
# the profile's (planner/configs/cpu.yaml lists them).
profile: cpu
navigation: both
