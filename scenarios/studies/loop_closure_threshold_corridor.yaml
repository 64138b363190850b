# The loop-closure threshold along the office corridor, whose look-alike stretches between side
# doors (a 6 m lidar) let a permissive threshold accept false closures: where the research's
# claim that poor closures are worse than none can show. docs/RESULTS.md "Loop-closure study".
name: loop_closure_threshold_corridor
description: graph SLAM loop-closure threshold 0.3-0.95, office corridor
scenario: office_corridor_slam
set:
  slam: {pipeline: graph}
  expect: {}
vary:
  - key: slam.loop_closure.threshold
    values: [0.3, 0.4, 0.5, 0.55, 0.7, 0.85, 0.9, 0.93, 0.95]
seeds: {first: 1, count: 5}
metrics: [slam.loop_closures.accepted, slam.loop_closures.false, slam.ate_rmse_m, slam.ate_x_rmse_m, slam.map.iou]
plots:
  - {x: slam.loop_closures.accepted, y: slam.ate_rmse_m}
  - {x: slam.loop_closures.false, y: slam.ate_rmse_m}
