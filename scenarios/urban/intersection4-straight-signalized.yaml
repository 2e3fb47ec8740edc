# straight through the signalized 4-way junction (south to north, green at start)
name: intersection4-straight-signalized
map: ../../maps/intersection4.net.xml
duration: 50
seed: 10
ego:
  route: [S2C, C2N]
  depart_pos: 100
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 400
  initial_vehicles: 10
  pedestrians_per_hour: 0
