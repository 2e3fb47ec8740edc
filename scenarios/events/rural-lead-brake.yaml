# rural road: whatever vehicle is ahead of the ego (a scripted bus, 32 m ahead) brakes to a stop in a bend
name: rural-lead-brake
map: ../../maps/rural.net.xml
duration: 60
seed: 74
ego:
  route: [east1, east2]
  depart_pos: 150
  depart_lane: 0
  depart_speed: 16
traffic:
  vehicles_per_hour: 200
  initial_vehicles: 4
  pedestrians_per_hour: 0
actors:
  - id: bus1
    type: bus
    depart_pos: 182
    depart_lane: 0
    depart_speed: 16
    max_speed: 16
events:
  - {at: 10.0, type: brake, target: lead, decel: 5.0, hold: 2.0}
