# generated: invdrive generate (tools/network_generator.h), seed 9009
name: gen-grid-9009
map: ../nets/gen-grid-9009.net.xml
duration: 52
seed: 9009
ego:
  route: [A0A1, A1B1]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 901
  initial_vehicles: 7
  pedestrians_per_hour: 276
render: {sun_elevation: 40, sun_azimuth: 37}
