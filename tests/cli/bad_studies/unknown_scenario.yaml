# expect: no_such_scenario
scenario: no_such_scenario
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01]}
seeds: [1]
