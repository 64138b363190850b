# Lost beams and spurious returns rising together: each point drops a share of the beams and
# replaces another share by a uniform random range. docs/RESULTS.md "Studies".
name: lidar_dropout_outliers
description: lidar dropout 0-20 % with outliers 0-5 % (zipped), four pipelines, living room
scenario: living_room_slam
set:
  sensors.imu: {rate: 200, noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}
vary:
  - zip:
      - {key: sensors.lidar2d.noise.dropout, values: [0.0, 0.05, 0.1, 0.2]}
      - {key: sensors.lidar2d.noise.outlier, values: [0.0, 0.01, 0.02, 0.05]}
  - key: slam.pipeline
    values: [lidar_odom, ekf_le, ekf_lei, graph]
seeds: {first: 1, count: 3}
metrics: [slam.ate_rmse_m, slam.rpe_per_m, slam.map.iou]
