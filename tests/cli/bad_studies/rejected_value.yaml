# expect: the scenario rejects the value '-0.01'
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01, -0.01]}
seeds: [1]
