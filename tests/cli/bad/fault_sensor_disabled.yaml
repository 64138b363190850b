# expect: faults.spikes.type: imu_spikes acts on sensors.imu, which is not enabled
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {rate: 10}
  encoders: {rate: 50}
faults:
  spikes: {type: imu_spikes, start: 1, end: 2, probability: 0.1, gyro: 1, accel: 1}
