# left turn at signalized J1 onto the north side street, permissive green across oncoming traffic
name: arterial-left-signalized
map: ../../maps/arterial.net.xml
duration: 40
seed: 31
ego:
  route: [eb0, n1_out]
  depart_pos: 150
  depart_lane: 1
  depart_speed: 8
traffic:
  vehicles_per_hour: 800
  initial_vehicles: 20
  pedestrians_per_hour: 0
