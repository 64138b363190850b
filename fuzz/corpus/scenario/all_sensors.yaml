# Every sensor with default noise on a 10.8 m route (about 22 s at 0.5 m/s) through the living
# room, the total station at the room's centre seeing the prism for most of it. `slamsim run scenarios/all_sensors.yaml
# --out out/all --record-sensors` writes the streams to out/all/sensors/.
name: all_sensors
description: every simulated sensor with its default noise, recorded on a short route
world: living_room
robot: mecanum
seed: 1
duration: 28
physics: {dt: 0.002}
start: {x: 0.95, y: 1.2, yaw: 0.0}
route:
  waypoints: [[5.5, 1.2], [6.8, 1.8], [6.8, 3.8], [4.0, 3.9]]
  closed: false
  speed: 0.5
ground_truth: {rate: 50}
sensors:
  lidar2d:
    rate: 16
    beams: 360
    range_min: 0.15
    range_max: 12.0
    noise: {range_sigma: 0.01, range_sigma_per_m: 0.001, dropout: 0.005, outlier: 0.001}
  lidar3d:
    pattern: spinning
    rate: 10
    rings: 16
    azimuth_steps: 1800
    noise: {range_sigma: 0.02}
  rgbd:
    rate: 30
    width: 640
    height: 480
    noise: {depth_sigma_b: 1.425e-3, edge_threshold: 0.05, grazing_angle_deg: 80, dropout: 0.001}
  imu:
    rate: 250
    noise:
      accel_noise_density: 2.0e-3
      accel_random_walk: 3.0e-3
      accel_turn_on_bias_sigma: 0.02
      gyro_noise_density: 1.7e-4
      gyro_random_walk: 2.0e-5
      gyro_turn_on_bias_sigma: 0.001
  encoders:
    rate: 50
    noise: {missed_tick: 0.001}
  total_station:
    rate: 10
    latency: 0.05
    noise: {angle_sigma_arcsec: 1.0, distance_sigma_mm: 2.0, distance_sigma_ppm: 2.0}
expect:
  route_complete: true
