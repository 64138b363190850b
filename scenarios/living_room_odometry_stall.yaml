# One lap of the living room mapped by graph SLAM while the wheel odometry stalls through every
# corner, as the odometry carried in the logs of fast-turning robots does: it freezes, then the
# motion of the whole stall arrives in one step. Each stall holds 110 readings of the 50 Hz
# encoders (2.2 s from just before the turn, 35 scans), so its release is a jump of about
# 0.48 m and 83 degrees (metrics.json: faults.<corner>.largest_jump_*). graph's front end
# starts ICP from the odometry step, so at each release it starts that far off.
# The expectations are what a front end that refuses a wrong odometry step should meet:
# without the stalls graph reaches ATE 0.005 m (IoU 0.98), without any odometry 0.014 m (0.98).
name: living_room_odometry_stall
description: graph SLAM on one lap of the living room, the wheel odometry stalling through every corner
world: living_room
robot: mecanum
seed: 42
duration: 60
physics: {dt: 0.002}
start: {x: 0.95, y: 1.2, yaw: 0.0}
route:
  waypoints: [[6.8, 1.2], [6.8, 4.0], [3.7, 4.0], [3.7, 7.1], [0.95, 7.1]]
  closed: true
  speed: 0.5                # m/s; the corners turn at the 1 rad/s yaw-rate limit, 80 deg in 1.8 s
sensors:
  lidar2d:
    rate: 16
    beams: 360
    noise: {range_sigma: 0.01, range_sigma_per_m: 0.001, dropout: 0.005, outlier: 0.001}
  encoders:
    rate: 50
    noise: {missed_tick: 0.001}
# One stall per corner: each window holds exactly the 110 readings of its stall, so the
# report's `during` window is the stall and the release (the first reading after `end`)
# begins no other.
faults:
  corner_1: {type: odometry_stall, start: 11.99, end: 14.19, settle: 5, probability: 1, messages: 110}
  corner_2: {type: odometry_stall, start: 18.59, end: 20.79, settle: 5, probability: 1, messages: 110}
  corner_3: {type: odometry_stall, start: 25.79, end: 27.99, settle: 5, probability: 1, messages: 110}
  corner_4: {type: odometry_stall, start: 33.09, end: 35.29, settle: 5, probability: 1, messages: 110}
  corner_5: {type: odometry_stall, start: 39.49, end: 41.69, settle: 5, probability: 1, messages: 110}
slam: {pipeline: graph}
expect:
  route_complete: true
  ate_rmse_max: 0.05
  map_iou_min: 0.9
