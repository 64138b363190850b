# expect: faults.frozen.stream: unknown value 'imu'
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {rate: 10}
  imu: {rate: 100}
  encoders: {rate: 50}
faults:
  frozen: {type: odometry_stall, start: 1, end: 2, stream: imu, probability: 1, messages: 4}
