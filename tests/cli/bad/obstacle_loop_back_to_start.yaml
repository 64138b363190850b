# expect: obstacles.trolley.waypoints: a loop returns to its first waypoint by itself; leave out the last
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
obstacles:
  trolley:
    kind: cart
    mode: loop
    waypoints: [[2.0, 2.0], [4.0, 2.0], [4.0, 3.0], [2.0, 2.0]]
