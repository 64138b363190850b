# expect: start_in_obstacle.yaml:6:9: start.x: the robot at (2.30, 4.70, yaw 0.50) covers the occupied cell
name: bad
world: living_room
duration: 5
# The middle of the sofa.
start: {x: 2.3, y: 4.7, yaw: 0.5}
route: {waypoints: [[2.0, 1.2]], closed: false}
