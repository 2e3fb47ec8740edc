# following a lead car (35 m ahead) that brakes hard (6 m/s^2) to a stop on the arterial
name: arterial-lead-brake
map: ../../maps/arterial.net.xml
duration: 60
seed: 70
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
  - id: lead
    type: car
    depart_pos: 135
    depart_lane: 0
    depart_speed: 10
    max_speed: 11
events:
  - {at: 5.0, type: brake, target: lead, decel: 6.0, hold: 2.0}
