# right turn out of the minor (south) road: yield to traffic from the left, no signal
name: tjunction-right-unprotected
map: ../../maps/tjunction.net.xml
duration: 45
seed: 22
ego:
  route: [S2J, J2E]
  depart_pos: 90
  depart_lane: 0
  depart_speed: 6
traffic:
  vehicles_per_hour: 700
  initial_vehicles: 10
  pedestrians_per_hour: 0
