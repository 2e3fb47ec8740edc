# enter from the south and take the 3rd exit (west) = a left turn through the roundabout
name: roundabout-exit3-left
map: ../../maps/roundabout.net.xml
duration: 55
seed: 51
ego:
  route: [S_in, ring_SE, ring_EN, ring_NW, W_out]
  depart_pos: 70
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 600
  initial_vehicles: 10
  pedestrians_per_hour: 0
