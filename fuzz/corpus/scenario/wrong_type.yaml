# expect: duration: expected a number
name: bad
world: living_room
duration: long
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
