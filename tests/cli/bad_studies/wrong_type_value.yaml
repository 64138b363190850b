# expect: the scenario rejects the value 'loud'
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01, loud]}
seeds: [1]
