# expect: values[1]: the value is empty (null)
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01, ~]}
seeds: [1]
