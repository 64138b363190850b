# The loop-closure study of the graph SLAM research in the living room: the acceptance
# threshold of the branch-and-bound match score, from permissive (216 closures on two laps) to
# strict (none), and what the closures do to the trajectory and the map. Closures are labelled
# true or false from the ground truth (0.15 m / 3 deg). docs/RESULTS.md "Loop-closure study".
name: loop_closure_threshold
description: graph SLAM loop-closure threshold 0.3-0.94 (216 to 0 closures), living room
scenario: living_room_slam
set:
  slam.pipeline: graph
  expect: {}
vary:
  - key: slam.loop_closure.threshold
    values: [0.3, 0.5, 0.7, 0.85, 0.9, 0.92, 0.925, 0.93, 0.935, 0.94]
seeds: {first: 1, count: 5}
metrics: [slam.loop_closures.accepted, slam.loop_closures.false, slam.ate_rmse_m, slam.map.iou]
plots:
  - {x: slam.loop_closures.accepted, y: slam.ate_rmse_m}
  - {x: slam.loop_closures.accepted, y: slam.map.iou}
