# left turn at the signal (south to west) on a permissive green: yield to oncoming traffic from the north
name: intersection4-left-signalized
map: ../../maps/intersection4.net.xml
duration: 60
seed: 11
ego:
  route: [S2C, C2W]
  depart_pos: 120
  depart_lane: 1
  depart_speed: 8
traffic:
  vehicles_per_hour: 600
  initial_vehicles: 12
  pedestrians_per_hour: 0
