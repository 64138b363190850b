# One 1.2 km loop of the large_loop floor at 1 m/s: east along the first 180 m wing, the
# serpentine through all six wings, south along the return corridor and back to the start.
# The route passes no place twice until its last 18 m, so the closure of the whole loop is the
# only one there is, and it comes after 1.2 km of drift; meanwhile every wing, junction and
# U-turn has look-alikes 10 m or 20 m away that a widened closure search will match. The
# corridors are 2.5 m wide and the robot keeps to their centre lines, leaving room for people.
name: large_loop
description: graph SLAM on a 1.2 km loop of long self-similar corridors, closed only at its end
world: large_loop
robot: mecanum
seed: 42
duration: 1260
physics: {dt: 0.002}
start: {x: 10.0, y: 0.0, yaw: 0.0}
route:
  waypoints: [[180, 0], [180, 10], [0, 10], [0, 20], [180, 20], [180, 30], [0, 30], [0, 40],
              [180, 40], [180, 50], [-8, 50], [-8, 0]]
  closed: true
  speed: 1.0
ground_truth: {rate: 50}
sensors:
  lidar2d:
    rate: 16
    beams: 360
    range_max: 12.0
    noise: {range_sigma: 0.01, range_sigma_per_m: 0.001, dropout: 0.005, outlier: 0.001}
  encoders:
    rate: 50
    noise: {missed_tick: 0.001}
slam: {pipeline: graph}
expect:
  route_complete: true
  ate_rmse_max: 0.15
  map_iou_min: 0.85
