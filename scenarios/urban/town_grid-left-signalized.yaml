# left turn at signalized grid junction B1 (north to west, permissive green)
name: town_grid-left-signalized
map: ../../maps/town_grid.net.xml
duration: 40
seed: 40
ego:
  route: [B0B1, B1A1]
  depart_pos: 40
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 600
  initial_vehicles: 20
  pedestrians_per_hour: 0
