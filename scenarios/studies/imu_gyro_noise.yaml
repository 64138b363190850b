# The gyro's white noise density against its bias instability (modelled as the bias random
# walk, Kalibr's gyroscope_random_walk) for ekf_lei, the pipeline that fuses the IMU; from a
# tactical-grade to a poor consumer MEMS gyro. docs/RESULTS.md "Studies".
name: imu_gyro_noise
description: gyro noise density x gyro bias random walk for ekf_lei, living room
scenario: living_room_slam
set:
  sensors.imu: {rate: 200, noise: {accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}
  slam.pipeline: ekf_lei
vary:
  - key: sensors.imu.noise.gyro_noise_density
    values: [1.7e-4, 1.0e-3, 5.0e-3, 2.0e-2]
    unit: rad/s/sqrt(Hz)
  - key: sensors.imu.noise.gyro_random_walk
    values: [2.0e-5, 2.0e-4, 2.0e-3]
    unit: rad/s^2/sqrt(Hz)
seeds: {first: 1, count: 3}
metrics: [slam.ate_rmse_m, slam.yaw_rmse_rad, slam.map.iou]
