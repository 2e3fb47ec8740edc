# 3-lane skewed variant: left turn west to north from the leftmost lane, permissive green
name: intersection4_wide-left-signalized
map: ../../maps/intersection4_wide.net.xml
duration: 60
seed: 100
ego:
  route: [W2C, C2N]
  depart_pos: 130
  depart_lane: 2
  depart_speed: 8
traffic:
  vehicles_per_hour: 700
  initial_vehicles: 15
  pedestrians_per_hour: 0
