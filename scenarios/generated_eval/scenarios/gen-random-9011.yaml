# generated: invdrive generate (tools/network_generator.h), seed 9011
name: gen-random-9011
map: ../nets/gen-random-9011.net.xml
duration: 60
seed: 9011
ego:
  route: [1021, 1121]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 6
traffic:
  vehicles_per_hour: 382
  initial_vehicles: 18
  pedestrians_per_hour: 0
render: {sun_elevation: 58, sun_azimuth: 309}
