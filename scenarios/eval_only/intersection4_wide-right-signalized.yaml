# 3-lane skewed variant: right turn east to north
name: intersection4_wide-right-signalized
map: ../../maps/intersection4_wide.net.xml
duration: 50
seed: 102
ego:
  route: [E2C, C2N]
  depart_pos: 120
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 600
  initial_vehicles: 12
  pedestrians_per_hour: 0
