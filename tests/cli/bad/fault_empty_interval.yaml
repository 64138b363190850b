# expect: faults.stuck.end: must be after start
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {rate: 10}
  encoders: {rate: 50}
faults:
  stuck: {type: encoder_stuck, start: 3, end: 3}
