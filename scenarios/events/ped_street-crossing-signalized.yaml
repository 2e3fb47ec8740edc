# a pedestrian steps onto the signalized crossing at P1 (against the red man) as the ego approaches on green
name: ped_street-crossing-signalized
map: ../../maps/ped_street.net.xml
duration: 45
seed: 75
ego:
  route: [a_e, b_e]
  depart_pos: 110
  depart_lane: 1
  depart_speed: 8
traffic:
  vehicles_per_hour: 300
  initial_vehicles: 6
  pedestrians_per_hour: 300
events:
  - {at: 6.0, type: pedestrian_crossing, crossing: "auto", speed: 1.4}
