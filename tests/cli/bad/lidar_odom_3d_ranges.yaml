# expect: slam.range_max: must be greater than range_min
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar3d: {mount: lidar3d}
slam: {pipeline: lidar_odom_3d, range_min: 5.0, range_max: 4.0}
