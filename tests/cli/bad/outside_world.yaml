# expect: outside_world.yaml:6:9: start.x: the robot at (12.00, 1.20, yaw 0.00) reaches beyond the floor plan
name: bad
world: living_room
duration: 5
# East of the living room's east wall (x = 10), beyond its floor plan.
start: {x: 12.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
