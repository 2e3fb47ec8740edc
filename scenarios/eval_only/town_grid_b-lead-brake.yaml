# 5x3 grid variant: lead car 30 m ahead brakes hard before junction C1
name: town_grid_b-lead-brake
map: ../../maps/town_grid_b.net.xml
duration: 50
seed: 106
ego:
  route: [C0C1, C1C2]
  depart_pos: 20
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 300
  initial_vehicles: 8
  pedestrians_per_hour: 0
actors:
  - id: lead
    type: car
    depart_pos: 50
    depart_lane: 0
    depart_speed: 8
    max_speed: 9
events:
  - {at: 3.0, type: brake, target: lead, decel: 6.0, hold: 2.0}
