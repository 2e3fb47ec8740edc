# cruise in the left highway lane past the merge area at 27.8 m/s
name: highway-cruise
map: ../../maps/highway_merge.net.xml
duration: 60
seed: 61
ego:
  route: [hw0, hw1, hw2]
  depart_pos: 200
  depart_lane: 1
  depart_speed: 25
traffic:
  vehicles_per_hour: 1200
  initial_vehicles: 12
  pedestrians_per_hour: 0
