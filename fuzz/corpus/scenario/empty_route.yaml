# expect: route.waypoints: must list at least one
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [], closed: false}
