# One lap of the living room mapped by graph SLAM while the wheel odometry spikes now and then,
# as in the logs of fast-turning robots: one reading off by about 23 degrees (and 5 cm), the
# next one true again. About one reading in fifty spikes (42 over the lap); a scan takes the
# reading before it, so about a third of the spikes reach graph's front end, which starts ICP
# from the odometry step: twice per such spike (into it and back out) from a guess 23 degrees
# off. The expectations are what a front end that refuses a wrong odometry step should meet:
# without the spikes graph reaches ATE 0.005 m (IoU 0.98), without any odometry 0.014 m (0.98).
name: living_room_odometry_spike
description: graph SLAM on one lap of the living room, the wheel odometry spiking by 23 degrees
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
faults:
  spikes:
    type: odometry_spike
    start: 5
    end: 50
    probability: 0.02       # per reading of the 50 Hz encoders
    translation: 0.05       # m, in a random direction
    rotation: 0.4           # rad (23 deg), random sign
slam: {pipeline: graph}
expect:
  route_complete: true
  ate_rmse_max: 0.05
  map_iou_min: 0.9
