# Two laps of the living room with every kind of sensor and transport fault, one after another,
# each followed by a quiet stretch to recover in (the odometry faults, which graph does not
# survive yet, have scenarios of their own: living_room_odometry_stall and _spike).
# metrics.json's `faults` gives the error before, during and after each. Run it with any
# pipeline: --set slam.pipeline=lidar_odom | ekf_le | ekf_lei | graph.
name: living_room_faults
description: every fault type in turn on two laps of the living room, mapped by graph SLAM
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
sensors:
  lidar2d:
    rate: 16
    beams: 360
    noise: {range_sigma: 0.01, range_sigma_per_m: 0.001, dropout: 0.005, outlier: 0.001}
  imu:
    rate: 200
    noise: {gyro_noise_density: 1.7e-4, accel_noise_density: 2.0e-3}
  encoders:
    rate: 50
    noise: {missed_tick: 0.001}
  total_station:
    rate: 10
    noise: {angle_sigma_arcsec: 1.0, distance_sigma_mm: 2.0}
faults:
  lidar_dark:              # the lidar sees nothing for 3 s (e.g. covered, or blinded)
    type: lidar_blackout
    start: 10
    end: 13
  imu_spikes:
    type: imu_spikes
    start: 20
    end: 30
    probability: 0.02
    gyro: 5.0              # rad/s on every axis, random sign
    accel: 30.0            # m/s^2
  imu_clipped:
    type: imu_saturation
    start: 32
    end: 38
    gyro_limit: 0.3        # rad/s: turns at the corners clip
    accel_limit: 12.0      # m/s^2
  wheel_slip:
    type: encoder_slip
    start: 40
    end: 48
    wheel: front_left
    slip: 0.4              # reports 40 % more rotation than it made
  wheel_stuck:
    type: encoder_stuck
    start: 50
    end: 56
    wheel: rear_right
  station_outliers:
    type: total_station_outliers
    start: 58
    end: 70
    probability: 0.1
    magnitude: 0.5         # m along the line of sight
  station_occluded:
    type: total_station_occlusion
    start: 72
    end: 78
  scans_late:
    type: delay
    start: 80
    end: 90
    stream: lidar2d
    delay: 0.25            # s, plus up to 0.15 s of jitter
    jitter: 0.15
  odometry_late:
    type: delay
    start: 92
    end: 100
    stream: encoders
    delay: 0.1
    jitter: 0.05
  scans_lost:
    type: drop
    start: 102
    end: 112
    stream: lidar2d
    probability: 0.5
  imu_lost:
    type: drop
    start: 114
    end: 124
    stream: imu
    probability: 0.3
  odometry_lost:
    type: drop
    start: 126
    end: 136
    stream: encoders
    probability: 0.5
slam: {pipeline: graph}
expect:
  route_complete: true
