# generated: invdrive generate (tools/network_generator.h), seed 9010
name: gen-spider-9010
map: ../nets/gen-spider-9010.net.xml
duration: 57
seed: 9010
ego:
  route: [B1B6, B6A1, A1B4, B4B3]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 867
  initial_vehicles: 29
  pedestrians_per_hour: 0
actors:
  - {id: lead, type: car, route: [B1B6, B6A1, A1B4, B4B3], depart_pos: 41, depart_lane: 0, depart_speed: 8, max_speed: 10}
events:
  - {at: 11, type: brake, target: lead, decel: 6.1, hold: 2}
render: {sun_elevation: 45, sun_azimuth: 67}
