# expect: route.checkpoints[0].waypoint: must be in [-2147483648, 2147483647], got 4294967296
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route:
  waypoints: [[2.0, 1.2], [2.0, 2.0]]
  closed: false
  checkpoints: [{waypoint: 4294967296, dwell: 1.0}]
