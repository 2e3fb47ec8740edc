# 5x3 grid variant: right turn at the right-before-left junction C1
name: town_grid_b-right-before-left
map: ../../maps/town_grid_b.net.xml
duration: 40
seed: 104
ego:
  route: [C0C1, C1D1]
  depart_pos: 60
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 500
  initial_vehicles: 15
  pedestrians_per_hour: 0
