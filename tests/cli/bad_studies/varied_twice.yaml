# expect: sensors.lidar2d.noise.range_sigma: varied twice
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01]}
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.02]}
seeds: [1]
