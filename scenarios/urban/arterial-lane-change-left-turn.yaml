# starts in the right lane, must change to the left lane before turning left at J2 (left turns only from lane 1)
name: arterial-lane-change-left-turn
map: ../../maps/arterial.net.xml
duration: 60
seed: 32
ego:
  route: [eb1, n2_out]
  depart_pos: 100
  depart_lane: 0
  depart_speed: 10
traffic:
  vehicles_per_hour: 800
  initial_vehicles: 20
  pedestrians_per_hour: 0
