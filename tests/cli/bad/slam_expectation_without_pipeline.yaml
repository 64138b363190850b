# expect: expect: SLAM expectations (ate_*, error_rate_max, map_*) need a slam.pipeline
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
expect: {ate_rmse_max: 0.05}
