# Wheel slip: the sliding friction between the rollers and the floor, from the models' 1.0
# down to an icy 0.05. The wheel odometry then overstates the travel, most at the accelerations
# and turns of the route. docs/RESULTS.md "Studies".
name: floor_friction
description: roller-floor friction 1.0-0.05, four pipelines, living room
scenario: living_room_slam
set:
  sensors.imu: {rate: 200, noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}
vary:
  - key: physics.floor_friction
    values: [1.0, 0.5, 0.25, 0.1, 0.05]
  - key: slam.pipeline
    values: [lidar_odom, ekf_le, ekf_lei, graph]
seeds: {first: 1, count: 3}
metrics: [slam.ate_rmse_m, slam.rpe_per_m, slam.map.iou, route.end_error_m]
