# expect: metrix: unknown key
scenario: living_room_slam
vary:
  - {key: sensors.lidar2d.noise.range_sigma, values: [0.01, 0.02]}
seeds: [1]
metrix: [slam.ate_rmse_m]
