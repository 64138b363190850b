# expect: sensors.rgbd.range_max: must be greater than range_min
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  rgbd: {range_min: 3.0, range_max: 2.0}
