# expect: faults.jolt.translation: must be in [0,
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {rate: 10}
  encoders: {rate: 50}
faults:
  jolt: {type: odometry_spike, start: 1, end: 2, probability: 1, translation: -0.5, rotation: 1.4}
