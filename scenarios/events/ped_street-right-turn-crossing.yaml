# right turn at signalized P1 while a pedestrian crosses the side street on the green man
name: ped_street-right-turn-crossing
map: ../../maps/ped_street.net.xml
duration: 40
seed: 77
ego:
  route: [a_e, s_out]
  depart_pos: 120
  depart_lane: 1
  depart_speed: 8
traffic:
  vehicles_per_hour: 300
  initial_vehicles: 6
  pedestrians_per_hour: 600
events:
  - {at: 5.0, type: pedestrian_crossing, crossing: ":P1_c2", speed: 1.3}
