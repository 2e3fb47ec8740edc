# highway: lead car 35 m ahead in the same lane brakes hard (6 m/s^2) to a stop from 22 m/s
name: highway-lead-brake
map: ../../maps/highway_merge.net.xml
duration: 60
seed: 72
ego:
  route: [hw0, hw1, hw2]
  depart_pos: 250
  depart_lane: 1
  depart_speed: 22
traffic:
  vehicles_per_hour: 800
  initial_vehicles: 8
  pedestrians_per_hour: 0
actors:
  - id: lead
    type: car
    depart_pos: 285
    depart_lane: 1
    depart_speed: 22
    max_speed: 22
events:
  - {at: 6.0, type: brake, target: lead, decel: 6.0, hold: 2.0}
