# a pedestrian walks onto the unsignalized mid-block zebra crossing at P2; the ego must yield
name: ped_street-zebra-unsignalized
map: ../../maps/ped_street.net.xml
duration: 45
seed: 76
ego:
  route: [b_e, c_e]
  depart_pos: 60
  depart_lane: 1
  depart_speed: 8
traffic:
  vehicles_per_hour: 300
  initial_vehicles: 6
  pedestrians_per_hour: 300
events:
  - {at: 9.0, type: pedestrian_crossing, crossing: ":P2_c0", speed: 1.2}
