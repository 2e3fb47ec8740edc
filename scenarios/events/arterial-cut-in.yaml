# a car in the adjacent left lane, 15 m ahead at similar speed, cuts into the ego lane
name: arterial-cut-in
map: ../../maps/arterial.net.xml
duration: 60
seed: 71
ego:
  route: [eb1, eb2]
  depart_pos: 100
  depart_lane: 0
  depart_speed: 10
traffic:
  vehicles_per_hour: 400
  initial_vehicles: 10
  pedestrians_per_hour: 0
actors:
  - id: cutter
    type: car
    route: [eb1, eb2]
    depart_pos: 115
    depart_lane: 1
    depart_speed: 10
    max_speed: 11
events:
  - {at: 4.0, type: cut_in, target: cutter}
