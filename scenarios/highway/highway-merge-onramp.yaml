# accelerate on the on-ramp and merge from the acceleration lane into highway traffic
name: highway-merge-onramp
map: ../../maps/highway_merge.net.xml
duration: 60
seed: 60
ego:
  route: [ramp, hw1, hw2]
  depart_pos: 30
  depart_lane: 0
  depart_speed: 15
traffic:
  vehicles_per_hour: 1500
  initial_vehicles: 15
  pedestrians_per_hour: 0
