# Down the 36 m office corridor and back, facing along it the whole way.
name: office_corridor
description: out and back along a long, feature-poor corridor
world: office_corridor
robot: mecanum
seed: 7
duration: 200
physics: {dt: 0.002}
start: {x: 1.0, y: 1.0, yaw: 0.0}
route:
  waypoints: [[34.5, 1.0], [34.5, 1.3], [1.0, 1.3]]
  closed: false
  speed: 0.5
  heading: fixed
ground_truth: {rate: 50}
expect:
  route_complete: true
  route_end_error_max: 0.05
