# generated: invdrive generate (tools/network_generator.h), seed 9007
name: gen-spider-9007
map: ../nets/gen-spider-9007.net.xml
duration: 60
seed: 9007
ego:
  route: [C3C4, C4B4, B4B1, B1C1, C1C2]
  depart_pos: 5
  depart_lane: 0
  depart_speed: 5
traffic:
  vehicles_per_hour: 572
  initial_vehicles: 5
  pedestrians_per_hour: 0
render: {sun_elevation: 48, sun_azimuth: 18}
