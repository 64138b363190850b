# expect: scenario: missing required key
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01]}
seeds: [1]
