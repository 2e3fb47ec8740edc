# generated: invdrive generate (tools/network_generator.h), seed 9006
name: gen-grid-9006
map: ../nets/gen-grid-9006.net.xml
duration: 60
seed: 9006
ego:
  route: [A0B0, B0B1, B1C1, C1D1]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 1013
  initial_vehicles: 8
  pedestrians_per_hour: 0
actors:
  - {id: lead, type: car, route: [A0B0, B0B1, B1C1, C1D1], depart_pos: 32, depart_lane: 0, depart_speed: 8, max_speed: 9}
events:
  - {at: 5, type: brake, target: lead, decel: 6.3, hold: 2}
render: {sun_elevation: 40, sun_azimuth: 3}
