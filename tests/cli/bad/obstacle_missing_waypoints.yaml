# expect: obstacles.walker.waypoints: missing required key
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
obstacles:
  walker: {kind: person, speed: 1.2}
