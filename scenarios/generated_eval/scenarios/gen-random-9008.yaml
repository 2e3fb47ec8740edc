# generated: invdrive generate (tools/network_generator.h), seed 9008
name: gen-random-9008
map: ../nets/gen-random-9008.net.xml
duration: 59
seed: 9008
ego:
  route: [692, 1317]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 6
traffic:
  vehicles_per_hour: 683
  initial_vehicles: 17
  pedestrians_per_hour: 0
render: {sun_elevation: 34, sun_azimuth: 176}
