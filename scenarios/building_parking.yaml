# The total-station research's small building parking lot: a loop of the lower deck, out
# through the doorway and up the 12 % ramp (6.8 degrees), then a loop of the upper deck,
# stopping at four checkpoints. The spinning lidar rides on the mast; the total station
# tracks the prism from the lower deck's setup, and from the upper deck's where that one
# cannot see it.
name: building_parking
description: two decks joined by a ramp, checkpoints, 3D lidar on the mast, total station
world: building_parking
robot: mecanum
seed: 7
duration: 400
physics: {dt: 0.002}
start: {x: 2.0, y: 10.0, yaw: 0.0}
route:
  waypoints: [[37.0, 10.0], [37.0, 12.0], [6.0, 12.0], [6.0, 21.75], [33.0, 21.75],
              [38.0, 21.75], [38.0, 10.0], [3.0, 10.0]]
  closed: false
  speed: 0.5
  checkpoints:
    - {waypoint: 1, dwell: 3.0}
    - {waypoint: 3, dwell: 3.0}
    - {waypoint: 5, dwell: 3.0}
    - {waypoint: 6, dwell: 3.0}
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
    station: "TS_L0, TS_L1"   # the lower deck's setup, then the upper deck's
    rate: 10
    noise: {angle_sigma_arcsec: 1.0, distance_sigma_mm: 2.0, distance_sigma_ppm: 2.0}
expect:
  route_complete: true
  route_end_error_max: 0.05
