# expect: plots[0].y: unknown metric 'slam.ate'
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01]}
seeds: [1]
plots:
  - {x: slam.loop_closures.accepted, y: slam.ate}
