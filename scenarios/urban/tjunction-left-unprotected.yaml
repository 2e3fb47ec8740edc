# left turn out of the minor (south) road: yield to traffic from both sides, no signal
name: tjunction-left-unprotected
map: ../../maps/tjunction.net.xml
duration: 50
seed: 21
ego:
  route: [S2J, J2W]
  depart_pos: 90
  depart_lane: 0
  depart_speed: 6
traffic:
  vehicles_per_hour: 700
  initial_vehicles: 10
  pedestrians_per_hour: 0
