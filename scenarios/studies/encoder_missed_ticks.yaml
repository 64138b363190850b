# Wheel encoders that miss a share of their ticks (the wheel turns, the count does not), which
# shortens the odometry the pipelines start their scan matching from. docs/RESULTS.md "Studies".
name: encoder_missed_ticks
description: encoder missed ticks 0.1-30 %, four pipelines, living room
scenario: living_room_slam
set:
  sensors.imu: {rate: 200, noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}
vary:
  - key: sensors.encoders.noise.missed_tick
    values: [0.001, 0.03, 0.1, 0.3]
  - key: slam.pipeline
    values: [lidar_odom, ekf_le, ekf_lei, graph]
seeds: {first: 1, count: 3}
metrics: [slam.ate_rmse_m, slam.rpe_per_m, slam.map.iou]
