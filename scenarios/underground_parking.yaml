# The total-station research's large underground parking: three aisles of an 84 x 52 m level
# between rows of near-identical cars and pillars, stopping at each turn. The spinning lidar
# rides on the mast; the total station has a setup in each aisle (the car rows hide the
# others) and measures from the first that sees the prism.
name: underground_parking
description: repetitive pillars and cars, checkpoints, 3D lidar on the mast, total station
world: underground_parking
robot: mecanum
seed: 11
duration: 420
physics: {dt: 0.002}
start: {x: 6.4, y: 10.5, yaw: 0.0}
route:
  waypoints: [[56.0, 10.5], [56.0, 26.5], [6.4, 26.5], [6.4, 42.5], [56.0, 42.5]]
  closed: false
  speed: 0.5
  checkpoints:
    - {waypoint: 0, dwell: 3.0}
    - {waypoint: 1, dwell: 3.0}
    - {waypoint: 2, dwell: 3.0}
    - {waypoint: 3, dwell: 3.0}
ground_truth: {rate: 50}
sensors:
  lidar2d:
    rate: 10
    beams: 720
    range_max: 30.0
    noise: {range_sigma: 0.01, range_sigma_per_m: 0.001, dropout: 0.005}
  lidar3d:
    mount: lidar3d
    pattern: spinning
    rate: 10
    rings: 16
    azimuth_steps: 1800
    range_max: 100.0
    noise: {range_sigma: 0.02}
  imu:
    rate: 200
  encoders:
    rate: 50
    noise: {missed_tick: 0.001}
  total_station:
    station: "TS1, TS2, TS3"   # one setup per aisle
    rate: 10
    noise: {angle_sigma_arcsec: 1.0, distance_sigma_mm: 2.0, distance_sigma_ppm: 2.0}
expect:
  route_complete: true
  route_end_error_max: 0.05
