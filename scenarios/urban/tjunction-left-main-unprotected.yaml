# left turn from the priority road into the minor road across oncoming traffic, no signal
name: tjunction-left-main-unprotected
map: ../../maps/tjunction.net.xml
duration: 50
seed: 23
ego:
  route: [E2J, J2S]
  depart_pos: 100
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 700
  initial_vehicles: 10
  pedestrians_per_hour: 0
