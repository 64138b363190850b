# expect: expect.map_iou_min: lidar_odom_3d makes a 3D map (map.pcd), not an occupancy map
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  lidar3d: {mount: lidar3d}
slam: {pipeline: lidar_odom_3d}
expect: {map_iou_min: 0.5}
