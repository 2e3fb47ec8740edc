# cpu-nav-both.yaml without the ego status: speed, acceleration and yaw rate do not enter the
# planning head (AD-MLP and BEV-Planner found that ego status flatters open loop). Every other key
# is the profile's (planner/configs/cpu.yaml lists them).
profile: cpu
navigation: both
ego_status: false
