# expect: slam.voxel_size: must be at least range_max / 320
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar3d: {mount: lidar3d}
slam: {pipeline: lidar_odom_3d, voxel_size: 0.1, range_max: 100}
