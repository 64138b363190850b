# Two pipelines x two lidar noise levels x two seeds on 10 s of living_room_slam: a small
# study for the report and Slurm tests (a categorical and a numeric parameter, one curve per
# pipeline).
name: pipelines_2x2
scenario: living_room_slam
set:
  duration: 10
  expect: {}
vary:
  - {key: slam.pipeline, values: [lidar_odom, ekf_le]}
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01, 0.02], unit: m}
seeds: [1, 2]
metrics: [slam.ate_rmse_m, slam.map.iou]
