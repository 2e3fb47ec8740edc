# right turn at the signal (north to west, green at start)
name: intersection4-right-signalized
map: ../../maps/intersection4.net.xml
duration: 50
seed: 12
ego:
  route: [N2C, C2W]
  depart_pos: 100
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 400
  initial_vehicles: 10
  pedestrians_per_hour: 0
