# straight west to east through the signal in dense traffic (queues at the stop line)
name: intersection4-dense-straight
map: ../../maps/intersection4.net.xml
duration: 60
seed: 13
ego:
  route: [W2C, C2E]
  depart_pos: 60
  depart_lane: 0
  depart_speed: 6
traffic:
  vehicles_per_hour: 1800
  initial_vehicles: 40
  pedestrians_per_hour: 0
