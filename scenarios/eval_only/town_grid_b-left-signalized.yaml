# 5x3 grid variant: left turn at signalized B1 (south to west)
name: town_grid_b-left-signalized
map: ../../maps/town_grid_b.net.xml
duration: 40
seed: 103
ego:
  route: [B0B1, B1A1]
  depart_pos: 60
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 500
  initial_vehicles: 15
  pedestrians_per_hour: 0
