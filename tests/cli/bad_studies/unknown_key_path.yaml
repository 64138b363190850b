# expect: sensors.lidar2d.noise.range_sigmaa: unknown key
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigmaa, values: [0.01, 0.02]}
seeds: [1]
