# generated: invdrive generate (tools/network_generator.h), seed 9000
name: gen-grid-9000
map: ../nets/gen-grid-9000.net.xml
duration: 53
seed: 9000
ego:
  route: [C3C2, C2C1]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 5
traffic:
  vehicles_per_hour: 991
  initial_vehicles: 6
  pedestrians_per_hour: 0
render: {sun_elevation: 79, sun_azimuth: 124}
