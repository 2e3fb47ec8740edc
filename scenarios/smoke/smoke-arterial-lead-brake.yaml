# lead car 30 m ahead brakes moderately (4 m/s^2) to a stop; ego must stop behind it
name: smoke-arterial-lead-brake
map: ../../maps/arterial.net.xml
duration: 15
seed: 2
ego:
  route: [eb2]
  depart_pos: 90
  depart_lane: 0
  depart_speed: 10
traffic:
  vehicles_per_hour: 0
  initial_vehicles: 0
  pedestrians_per_hour: 0
actors:
  - id: lead
    type: car
    depart_pos: 120
    depart_lane: 0
    depart_speed: 10
    max_speed: 10
events:
  - {at: 4.0, type: brake, target: lead, decel: 4.0}
