# following a lead car that brakes (4 m/s^2) to a stop, waits 1 s and drives on
name: smoke-arterial-lead-brake
map: ../../maps/arterial.net.xml
duration: 15
seed: 2
ego:
  route: [eb2]
  depart_pos: 100
  arrival_pos: 190
  depart_lane: 0
  depart_speed: 10
actors:
  - id: lead
    type: car
    depart_pos: 130
    depart_lane: 0
    depart_speed: 10
    max_speed: 10
events:
  - {at: 2.0, type: brake, target: lead, decel: 4.0, hold: 1.0}
