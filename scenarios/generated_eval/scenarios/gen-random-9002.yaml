# generated: invdrive generate (tools/network_generator.h), seed 9002
name: gen-random-9002
map: ../nets/gen-random-9002.net.xml
duration: 60
seed: 9002
ego:
  route: [-323, -183]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 5
traffic:
  vehicles_per_hour: 1143
  initial_vehicles: 21
  pedestrians_per_hour: 0
render: {sun_elevation: 37, sun_azimuth: 47}
