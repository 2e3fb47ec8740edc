# highway: a truck in the left lane, 18 m ahead at similar speed, cuts into the ego's right lane
name: highway-cut-in
map: ../../maps/highway_merge.net.xml
duration: 60
seed: 73
ego:
  route: [hw0, hw1, hw2]
  depart_pos: 250
  depart_lane: 0
  depart_speed: 22
traffic:
  vehicles_per_hour: 800
  initial_vehicles: 8
  pedestrians_per_hour: 0
actors:
  - id: cutter
    type: truck
    route: [hw0, hw1, hw2]
    depart_pos: 268
    depart_lane: 1
    depart_speed: 22
    max_speed: 23
events:
  - {at: 5.0, type: cut_in, target: cutter}
