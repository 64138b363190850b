# expect: physics.jacobian: unknown value 'banded'
name: bad
world: living_room
duration: 5
physics: {jacobian: banded}
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
