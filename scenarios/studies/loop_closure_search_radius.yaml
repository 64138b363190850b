# The loop-closure study's second parameter: how far from the current estimate finished
# submaps are tried as closures (m), at the default threshold. docs/RESULTS.md
# "Loop-closure study".
name: loop_closure_search_radius
description: graph SLAM loop-closure search radius 0.25-10 m, living room
scenario: living_room_slam
set:
  slam.pipeline: graph
  expect: {}
vary:
  - key: slam.loop_closure.search_radius
    values: [0.25, 0.5, 1.0, 2.0, 4.0, 6.0, 10.0]
    unit: m
seeds: {first: 1, count: 5}
metrics: [slam.loop_closures.accepted, slam.loop_closures.false, slam.ate_rmse_m, slam.map.iou]
plots:
  - {x: slam.loop_closures.accepted, y: slam.ate_rmse_m}
  - {x: slam.loop_closures.accepted, y: slam.map.iou}
