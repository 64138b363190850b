# The pipelines along the office corridor with a 6 m lidar, where between side doors the scans
# look alike along the corridor axis x: the error along x shows the degeneracy.
# docs/RESULTS.md "SLAM in simulation".
name: fusion_office_corridor
description: every pipeline on office_corridor_slam, seeds 1-5
scenario: office_corridor_slam
vary:
  - key: slam
    values:
      - {pipeline: lidar_odom}
      - {pipeline: ekf_le}
      - {pipeline: ekf_lei}
      - {pipeline: ekf_lei, imu_noise: {accel_noise_density: 10}}
      - {pipeline: graph}
seeds: {first: 1, count: 5}
metrics: [slam.ate_x_rmse_m, slam.ate_rmse_m, slam.yaw_rmse_rad]
