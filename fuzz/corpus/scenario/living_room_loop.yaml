# The default scenario: two laps of a closed loop through the living room's open centre,
# the north hallway and both hallway doors.
name: living_room_loop
description: two laps through the living room, its hallway and both door frames
world: living_room
robot: mecanum
seed: 42
duration: 150          # simulated seconds
physics: {dt: 0.002}
start: {x: 0.95, y: 1.2, yaw: 0.0}
route:
  waypoints: [[6.8, 1.2], [6.8, 4.0], [3.7, 4.0], [3.7, 7.1], [0.95, 7.1]]
  closed: true
  laps: 2
  speed: 0.4
  acceleration: 0.5
  heading: along_path
ground_truth: {rate: 50}
slam: {pipeline: none}
expect:
  route_complete: true
  route_end_error_max: 0.05
