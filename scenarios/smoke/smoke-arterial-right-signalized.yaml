# right turn at signalized J2 onto the south side street (green at start)
name: smoke-arterial-right-signalized
map: ../../maps/arterial.net.xml
duration: 15
seed: 3
ego:
  route: [eb1, s2_out]
  depart_pos: 205
  arrival_pos: 45
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 200
  initial_vehicles: 5
  pedestrians_per_hour: 0
