# the rural bends westbound at dusk in fog (render variation)
name: rural-curves-dusk-fog
map: ../../maps/rural.net.xml
duration: 55
seed: 64
ego:
  route: [west2, west1]
  depart_pos: 250
  depart_lane: 0
  depart_speed: 15
traffic:
  vehicles_per_hour: 300
  initial_vehicles: 6
  pedestrians_per_hour: 0
render: {sun_elevation: 4, sun_azimuth: 260, fog: 0.4, brightness: 0.6}
