# curvy two-lane rural road at 22 m/s, oncoming traffic, eastbound
name: rural-curves
map: ../../maps/rural.net.xml
duration: 55
seed: 63
ego:
  route: [east0, east1]
  depart_pos: 250
  depart_lane: 0
  depart_speed: 15
traffic:
  vehicles_per_hour: 300
  initial_vehicles: 6
  pedestrians_per_hour: 0
