# enter from the east and take the 1st exit (north) = a right turn
name: roundabout-exit1-right
map: ../../maps/roundabout.net.xml
duration: 45
seed: 52
ego:
  route: [E_in, ring_EN, N_out]
  depart_pos: 60
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 600
  initial_vehicles: 10
  pedestrians_per_hour: 0
