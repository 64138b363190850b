# The default loop with the 2D lidar and wheel encoders at default noise, mapped by lidar_odom
# in lockstep; scored against ground truth and the living room's floor plan.
name: living_room_slam
description: lidar_odom on two laps of the living room loop
world: living_room
robot: mecanum
seed: 42
duration: 150
physics: {dt: 0.002}
start: {x: 0.95, y: 1.2, yaw: 0.0}
route:
  waypoints: [[6.8, 1.2], [6.8, 4.0], [3.7, 4.0], [3.7, 7.1], [0.95, 7.1]]
  closed: true
  laps: 2
  speed: 0.4
ground_truth: {rate: 50}
sensors:
  lidar2d:
    rate: 16
    beams: 360
    noise: {range_sigma: 0.01, range_sigma_per_m: 0.001, dropout: 0.005, outlier: 0.001}
  encoders:
    rate: 50
    noise: {missed_tick: 0.001}
slam: {pipeline: lidar_odom}
expect:
  route_complete: true
  ate_rmse_max: 0.05
  map_iou_min: 0.8
