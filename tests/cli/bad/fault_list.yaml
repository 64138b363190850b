# expect: faults: expected a section
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {rate: 10}
  encoders: {rate: 50}
faults:
  - {type: drop, start: 1, end: 2, stream: lidar2d, probability: 0.5}
