# expect: zipped parameters need as many values each
scenario: living_room_slam
vary:
  - zip:
      - {key: sensors.lidar2d.noise.dropout, values: [0.0, 0.01, 0.05]}
      - {key: sensors.lidar2d.noise.outlier, values: [0.0, 0.01]}
seeds: [1]
