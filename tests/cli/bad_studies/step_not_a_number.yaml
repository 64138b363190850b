# expect: step: expected a number, got 'small'
scenario: living_room_slam
vary:
  - key: sensors.lidar2d.noise.range_sigma
    range: {start: 0.0, stop: 0.1, step: small}
seeds: [1]
