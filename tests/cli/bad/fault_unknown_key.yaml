# expect: faults.late.deley: unknown key
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {rate: 10}
  encoders: {rate: 50}
faults:
  late: {type: delay, start: 1, end: 2, stream: lidar2d, delay: 0.1, deley: 0.2}
