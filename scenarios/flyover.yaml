# The total-station research's building flyover: 216 m along an enclosed bridge whose windows,
# lights and benches repeat every few metres, stopping at two checkpoints. The spinning lidar
# rides on the mast; the total station at the bridge's middle (TS2) sees the prism along all
# of it.
name: flyover
description: a long feature-poor corridor, checkpoints, 3D lidar on the mast, total station
world: flyover
robot: mecanum
seed: 13
duration: 300
physics: {dt: 0.002}
start: {x: 2.0, y: 2.0, yaw: 0.0}
route:
  waypoints: [[74.0, 2.0], [146.0, 2.0], [218.0, 2.0]]
  closed: false
  speed: 0.8
  checkpoints:
    - {waypoint: 0, dwell: 3.0}
    - {waypoint: 1, dwell: 3.0}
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
    station: TS2
    rate: 10
    max_range: 300.0
    noise: {angle_sigma_arcsec: 1.0, distance_sigma_mm: 2.0, distance_sigma_ppm: 2.0}
expect:
  route_complete: true
  route_end_error_max: 0.05
