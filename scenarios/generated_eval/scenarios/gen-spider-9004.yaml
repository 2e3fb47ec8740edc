# generated: invdrive generate (tools/network_generator.h), seed 9004
name: gen-spider-9004
map: ../nets/gen-spider-9004.net.xml
duration: 54
seed: 9004
ego:
  route: [B5B6, B6A1, A1B5]
  depart_pos: 5
  depart_lane: 1
  depart_speed: 8
traffic:
  vehicles_per_hour: 459
  initial_vehicles: 13
  pedestrians_per_hour: 380
actors:
  - {id: lead, type: car, route: [B5B6, B6A1, A1B5], depart_pos: 44, depart_lane: 1, depart_speed: 8, max_speed: 10}
events:
  - {at: 6, type: brake, target: lead, decel: 4.2, hold: 4}
render: {sun_elevation: 76, sun_azimuth: 161}
