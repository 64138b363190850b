# expect: obstacles.walker.speed: must be in (0, 5], got 0
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
obstacles:
  walker: {kind: person, waypoints: [[2.0, 2.0], [4.0, 2.0]], speed: 0}
