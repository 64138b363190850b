# Three lidar noise levels x three seeds on a shortened living_room_slam (tests/cli/sweep_test.sh).
name: living_room_3x3
description: lidar range noise on 30 s of the living room loop
scenario: living_room_slam
set:
  duration: 30
  expect: {}
vary:
  - key: sensors.lidar2d.noise.range_sigma
    range: {start: 0.01, stop: 0.03, step: 0.01}
    unit: m
seeds: [1, 2, 3]
metrics: [slam.ate_rmse_m, slam.map.iou]
