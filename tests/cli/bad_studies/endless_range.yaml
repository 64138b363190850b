# expect: values (at most 100000)
scenario: living_room_slam
vary:
  - key: sensors.lidar2d.noise.range_sigma
    range: {start: 0.0, stop: 1.0, step: 1.0e-9}
seeds: [1]
