# Out and back along the 36 m corridor with a short-range (6 m) lidar: between the side doors
# every scan looks the same along the corridor axis, the classic degeneracy of 2D scan matching.
# Run with slam.pipeline lidar_odom, ekf_le or ekf_lei (ScenarioRunTest compares them).
name: office_corridor_slam
description: scan matching is degenerate along a feature-poor corridor; fusion carries it
world: office_corridor
robot: mecanum
seed: 7
duration: 200
physics: {dt: 0.002}
start: {x: 1.0, y: 1.0, yaw: 0.0}
route:
  waypoints: [[34.5, 1.0], [34.5, 1.3], [1.0, 1.3]]
  closed: false
  speed: 0.5
  heading: fixed
ground_truth: {rate: 50}
sensors:
  lidar2d:
    rate: 16
    beams: 360
    range_max: 6.0
    noise: {range_sigma: 0.01, range_sigma_per_m: 0.001}
  encoders:
    rate: 50
  imu:
    rate: 200
    noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, accel_noise_density: 2.0e-3}
slam: {pipeline: ekf_lei}
expect:
  route_complete: true
  ate_rmse_max: 0.1
