# expect: start.x: must be a finite number
name: bad
world: living_room
duration: 5
start: {x: .nan, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
