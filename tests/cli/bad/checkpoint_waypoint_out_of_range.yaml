# expect: route.checkpoints[0].waypoint: must be in [0, 1]
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route:
  waypoints: [[2.0, 1.2], [2.0, 2.0]]
  closed: false
  checkpoints: [{waypoint: 2, dwell: 1.0}]
