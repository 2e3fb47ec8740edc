# generated: invdrive generate (tools/network_generator.h), seed 9001
name: gen-spider-9001
map: ../nets/gen-spider-9001.net.xml
duration: 52
seed: 9001
ego:
  route: [B5A1, A1B2, B2C2]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 7
traffic:
  vehicles_per_hour: 1174
  initial_vehicles: 8
  pedestrians_per_hour: 0
render: {sun_elevation: 31, sun_azimuth: 45}
