# expect: physics.dt: must be in (0, 0.01]
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
physics: {dt: -0.001}
