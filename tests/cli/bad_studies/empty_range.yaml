# expect: the range is empty
scenario: living_room_slam
vary:
  - key: sensors.lidar2d.noise.range_sigma
    range: {start: 0.1, stop: 0.0, step: 0.01}
seeds: [1]
