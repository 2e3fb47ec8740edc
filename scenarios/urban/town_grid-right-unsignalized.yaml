# right turn at the unsignalized priority junction A2 on the grid edge
name: town_grid-right-unsignalized
map: ../../maps/town_grid.net.xml
duration: 40
seed: 41
ego:
  route: [A1A2, A2B2]
  depart_pos: 30
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 600
  initial_vehicles: 20
  pedestrians_per_hour: 0
