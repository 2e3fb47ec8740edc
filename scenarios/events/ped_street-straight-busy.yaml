# westbound straight through the zebra and the signal with many random pedestrians (no scripted event)
name: ped_street-straight-busy
map: ../../maps/ped_street.net.xml
duration: 45
seed: 78
ego:
  route: [c_w, b_w]
  depart_pos: 40
  depart_lane: 1
  depart_speed: 8
traffic:
  vehicles_per_hour: 400
  initial_vehicles: 8
  pedestrians_per_hour: 1200
