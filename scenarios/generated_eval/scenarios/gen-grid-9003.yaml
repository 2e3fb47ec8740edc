# generated: invdrive generate (tools/network_generator.h), seed 9003
name: gen-grid-9003
map: ../nets/gen-grid-9003.net.xml
duration: 57
seed: 9003
ego:
  route: [C1B1, B1B2, B2A2]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 3
traffic:
  vehicles_per_hour: 798
  initial_vehicles: 18
  pedestrians_per_hour: 487
render: {sun_elevation: 62, sun_azimuth: 131}
