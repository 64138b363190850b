# expect: seed 3 is listed twice
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01]}
seeds: [1, 3, 3]
