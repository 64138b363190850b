# The pipelines side by side on two laps of the living room with a 200 Hz IMU added;
# ekf_lei also with its accelerometer de-weighted (accel noise density 10), to show what the
# accelerometer adds. docs/RESULTS.md "SLAM in simulation".
name: fusion_living_room
description: every pipeline on living_room_slam with a 200 Hz IMU, seeds 1-5
scenario: living_room_slam
set:
  sensors.imu: {rate: 200, noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}
vary:
  - key: slam
    values:
      - {pipeline: lidar_odom}
      - {pipeline: ekf_le}
      - {pipeline: ekf_lei}
      - {pipeline: ekf_lei, imu_noise: {accel_noise_density: 10}}
      - {pipeline: graph}
seeds: {first: 1, count: 5}
metrics: [slam.ate_rmse_m, slam.ate_rmse_aligned_m, slam.rpe_per_m, slam.rpe_per_s_m, slam.map.iou]
