# expect: seeds: missing required key
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01]}
