# expect: world: unknown world 'attic'
name: bad
world: attic
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
