# 3-lane skewed variant: straight west to east in dense traffic (green at start)
name: intersection4_wide-straight-dense
map: ../../maps/intersection4_wide.net.xml
duration: 60
seed: 101
ego:
  route: [W2C, C2E]
  depart_pos: 100
  depart_lane: 1
  depart_speed: 6
traffic:
  vehicles_per_hour: 2000
  initial_vehicles: 45
  pedestrians_per_hour: 0
