# expect: sensors.raycaster: unknown value 'optix'
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  raycaster: optix
  lidar2d: {}
