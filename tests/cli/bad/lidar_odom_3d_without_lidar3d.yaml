# expect: slam.pipeline: lidar_odom_3d needs sensors.lidar3d
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar2d: {}
  encoders: {}
slam: {pipeline: lidar_odom_3d}
