# straight cruise along one arterial block (eastbound, right lane), light traffic
name: smoke-arterial-straight
map: ../../maps/arterial.net.xml
duration: 15
seed: 1
ego:
  route: [eb1]
  depart_pos: 130
  depart_lane: 0
  depart_speed: 10
traffic:
  vehicles_per_hour: 200
  initial_vehicles: 5
  pedestrians_per_hour: 0
