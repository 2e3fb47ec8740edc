# westbound, starts in the left lane, must change to the right lane before turning right at J2 (right turns only from lane 0)
name: arterial-lane-change-right-turn
map: ../../maps/arterial.net.xml
duration: 60
seed: 33
ego:
  route: [wb2, n2_out]
  depart_pos: 100
  depart_lane: 1
  depart_speed: 10
traffic:
  vehicles_per_hour: 800
  initial_vehicles: 20
  pedestrians_per_hour: 0
