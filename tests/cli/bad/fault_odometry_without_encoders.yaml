# expect: faults.jolt.type: odometry_spike acts on sensors.encoders, which is not enabled
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {rate: 10}
faults:
  jolt: {type: odometry_spike, start: 1, end: 2, probability: 1, translation: 0.5, rotation: 1.4}
