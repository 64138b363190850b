# expect: obstacles.walker one: an obstacle's name may hold only letters, digits, '_' and '-'
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
obstacles:
  walker one: {kind: person, waypoints: [[2.0, 2.0], [4.0, 2.0]]}
