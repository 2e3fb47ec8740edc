# generated: invdrive generate (tools/network_generator.h), seed 9005
name: gen-random-9005
map: ../nets/gen-random-9005.net.xml
duration: 55
seed: 9005
ego:
  route: [-3, 7]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 4
traffic:
  vehicles_per_hour: 593
  initial_vehicles: 29
  pedestrians_per_hour: 0
render: {sun_elevation: 49, sun_azimuth: 134}
