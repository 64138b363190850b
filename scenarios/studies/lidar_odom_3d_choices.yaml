# Where lidar_odom_3d departs from KISS-ICP, one choice at a time, on the first 60 s of the
# building parking lot's survey route (the robot starts from rest and crosses the lower deck,
# about 29 m): the defaults, KISS-ICP's car thresholds, no wheel odometry (constant velocity),
# both, point to point everywhere, one de-skew pass, no de-skew. docs/SLAM.md "lidar_odom_3d".
name: lidar_odom_3d_choices
description: lidar_odom_3d's departures from KISS-ICP, one at a time, building_parking 60 s
scenario: building_parking
set:
  duration: 60
  expect: {}
  sensors.total_station: {enabled: false}
vary:
  - key: slam
    values:
      - {pipeline: lidar_odom_3d}
      - {pipeline: lidar_odom_3d, initial_threshold: 2.0, min_motion: 0.1}
      - {pipeline: lidar_odom_3d, wheel_odometry: false}
      - {pipeline: lidar_odom_3d, wheel_odometry: false, initial_threshold: 2.0, min_motion: 0.1}
      - {pipeline: lidar_odom_3d, point_to_plane: false}
      - {pipeline: lidar_odom_3d, deskew_passes: 1}
      - {pipeline: lidar_odom_3d, deskew: false}
seeds: {first: 1, count: 3}
metrics: [slam.3d.ate_rmse_m, slam.3d.error_rate, slam.3d.drift_per_100m_m, slam.ate_rmse_m, slam.map_cloud.mean_distance_m]
