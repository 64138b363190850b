# People and a cart in the office corridor while the robot drives 21 m along it with a 2D lidar:
# two cross the corridor from side doors just ahead of the robot, one walks the way the robot
# goes a little faster than it, one comes towards it, and a cart is pushed along further on.
# Along this corridor the walls constrain a scan match mostly sideways; the people are the
# features that move. A scan matcher that takes them for walls drifts with them. Run with
# `--set "obstacles={}"` for the same drive in an empty corridor.
name: office_corridor_people
description: people crossing and walking along the corridor ahead of a lidar-only robot
world: office_corridor
robot: mecanum
seed: 7
duration: 50
physics: {dt: 0.002}
start: {x: 1.0, y: 1.0, yaw: 0.0}
route:
  waypoints: [[22.0, 1.0]]
  closed: false
  speed: 0.5
  heading: fixed
ground_truth: {rate: 50}
sensors:
  lidar2d:
    rate: 16
    beams: 360
    noise: {range_sigma: 0.01, range_sigma_per_m: 0.001, dropout: 0.005, outlier: 0.001}
  encoders:
    rate: 50
obstacles:
  # Out of the first north door, across to the south wall and back, as the robot comes by.
  crossing_north:
    kind: person
    waypoints: [[5.0, 2.15], [5.0, 0.35]]
    speed: 1.0
    start_time: 6.0
  # Out of the first south door and across, while the robot is a few metres away.
  crossing_south:
    kind: person
    waypoints: [[9.0, -0.15], [9.0, 1.7]]
    speed: 1.1
    start_time: 12.0
  # Along the north side the way the robot goes, a little faster, then back.
  ahead:
    kind: person
    waypoints: [[3.0, 1.55], [26.0, 1.55]]
    speed: 0.6
  # Towards the robot along the south side, then back.
  oncoming:
    kind: person
    waypoints: [[24.0, 0.45], [2.0, 0.45]]
    speed: 1.2
    offset: 4.0
  # A cart pushed slowly along the north side, further down the corridor.
  trolley:
    kind: cart
    waypoints: [[16.0, 1.55], [30.0, 1.55]]
    speed: 0.4
    size: [1.0, 0.6, 1.0]
# Points on what moves are left out of the match and the map, and the wheels hold the
# corridor's axis (both off by default: see SLAM.md).
slam: {pipeline: lidar_odom, reject_moving: true, odometry_prior: true}
expect:
  route_complete: true
  ate_rmse_max: 0.1
