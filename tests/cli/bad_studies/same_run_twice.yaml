# expect: give the same run (seed 1): list each value once
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01, 0.010]}
seeds: [1]
