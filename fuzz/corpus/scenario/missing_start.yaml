# expect: start: missing required section
name: bad
world: living_room
duration: 5
route: {waypoints: [[2.0, 1.2]], closed: false}
