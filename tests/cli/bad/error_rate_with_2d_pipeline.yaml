# expect: expect.error_rate_max: lidar_odom estimates in 2D; this scores a 3D pipeline
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {}
slam: {pipeline: lidar_odom}
expect: {error_rate_max: 0.01}
