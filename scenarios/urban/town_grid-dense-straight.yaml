# straight north across the grid through signalized B1 and unsignalized B2 in dense traffic
name: town_grid-dense-straight
map: ../../maps/town_grid.net.xml
duration: 60
seed: 43
ego:
  route: [B0B1, B1B2, B2B3]
  depart_pos: 20
  depart_lane: 0
  depart_speed: 6
traffic:
  vehicles_per_hour: 1500
  initial_vehicles: 50
  pedestrians_per_hour: 0
