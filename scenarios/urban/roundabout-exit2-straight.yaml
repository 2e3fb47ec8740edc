# enter the single-lane roundabout from the west, yield to circulating traffic, take the 2nd exit (east)
name: roundabout-exit2-straight
map: ../../maps/roundabout.net.xml
duration: 50
seed: 50
ego:
  route: [W_in, ring_WS, ring_SE, E_out]
  depart_pos: 60
  depart_lane: 0
  depart_speed: 8
traffic:
  vehicles_per_hour: 600
  initial_vehicles: 10
  pedestrians_per_hour: 0
