# expect: set.route.speed: the scenario rejects this override
scenario: living_room_slam
set:
  route.speed: -1
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01]}
seeds: [1]
