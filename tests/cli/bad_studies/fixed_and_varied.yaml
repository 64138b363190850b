# expect: slam.pipeline: varied, and also fixed by slam.pipeline (set: or --set)
scenario: living_room_slam
set:
  slam.pipeline: graph
vary:
  - {key: slam.pipeline, values: [lidar_odom, ekf_le]}
seeds: [1]
