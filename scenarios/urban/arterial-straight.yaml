# straight through signalized J2 along the 2+2-lane arterial (eastbound, left lane)
name: arterial-straight
map: ../../maps/arterial.net.xml
duration: 60
seed: 30
ego:
  route: [eb1, eb2]
  depart_pos: 150
  depart_lane: 1
  depart_speed: 10
traffic:
  vehicles_per_hour: 800
  initial_vehicles: 20
  pedestrians_per_hour: 0
