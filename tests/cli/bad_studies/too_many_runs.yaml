# expect: the study has more than 200000 runs
scenario: living_room_slam
vary:
  - key: sensors.lidar2d.noise.range_sigma
    range: {start: 0.0, stop: 0.05, step: 0.00001}
  - key: route.speed
    range: {start: 0.1, stop: 0.5, step: 0.001}
seeds: [1]
