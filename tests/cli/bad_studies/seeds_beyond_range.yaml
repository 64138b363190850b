# expect: seeds.count: the last seed would exceed the scenario's largest seed 9e15
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01]}
seeds: {first: 8999999999999995, count: 10}
