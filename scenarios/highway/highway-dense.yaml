# right highway lane through the merge area in dense traffic with merging ramp vehicles
name: highway-dense
map: ../../maps/highway_merge.net.xml
duration: 60
seed: 62
ego:
  route: [hw0, hw1, hw2]
  depart_pos: 200
  depart_lane: 0
  depart_speed: 20
traffic:
  vehicles_per_hour: 2800
  initial_vehicles: 35
  pedestrians_per_hour: 0
