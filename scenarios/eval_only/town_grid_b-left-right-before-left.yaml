# 5x3 grid variant: left turn at right-before-left junction C1 (yield to the right and to oncoming)
name: town_grid_b-left-right-before-left
map: ../../maps/town_grid_b.net.xml
duration: 45
seed: 105
ego:
  route: [B1C1, C1C2]
  depart_pos: 20
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 500
  initial_vehicles: 15
  pedestrians_per_hour: 0
