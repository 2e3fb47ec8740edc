# westbound straight through J3 in dense traffic on both lanes
name: arterial-dense
map: ../../maps/arterial.net.xml
duration: 60
seed: 34
ego:
  route: [wb3, wb2]
  depart_pos: 100
  depart_lane: 0
  depart_speed: 6
traffic:
  vehicles_per_hour: 2000
  initial_vehicles: 60
  pedestrians_per_hour: 0
