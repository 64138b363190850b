# How each pipeline degrades as the 2D lidar's range noise grows, on two laps of the living
# room with a 200 Hz IMU added (for ekf_lei). docs/RESULTS.md "Studies".
name: lidar_range_noise
description: lidar range noise (sigma, per beam) from 0.5 cm to 8 cm, four pipelines, living room
scenario: living_room_slam
set:
  sensors.imu: {rate: 200, noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}
vary:
  - key: sensors.lidar2d.noise.range_sigma
    values: [0.005, 0.02, 0.04, 0.08]
    unit: m
  - key: slam.pipeline
    values: [lidar_odom, ekf_le, ekf_lei, graph]
seeds: {first: 1, count: 3}
metrics: [slam.ate_rmse_m, slam.rpe_per_m, slam.map.iou]
