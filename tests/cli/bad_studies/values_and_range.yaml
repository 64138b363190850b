# expect: give either values: [...] or range: {...}
scenario: living_room_slam
vary:
  - key: sensors.lidar2d.noise.range_sigma
    values: [0.01]
    range: {start: 0.0, stop: 0.1, step: 0.05}
seeds: [1]
