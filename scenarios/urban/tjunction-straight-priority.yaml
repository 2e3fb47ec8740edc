# straight along the priority road past the unsignalized T-junction
name: tjunction-straight-priority
map: ../../maps/tjunction.net.xml
duration: 55
seed: 20
ego:
  route: [W2J, J2E]
  depart_pos: 50
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 500
  initial_vehicles: 8
  pedestrians_per_hour: 0
