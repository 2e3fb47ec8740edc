# left turn at the unsignalized inner junction B2 (yield to oncoming and crossing traffic)
name: town_grid-left-unsignalized
map: ../../maps/town_grid.net.xml
duration: 40
seed: 42
ego:
  route: [A2B2, B2B3]
  depart_pos: 30
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 600
  initial_vehicles: 20
  pedestrians_per_hour: 0
