# expect: unknown value 'gmaping'
scenario: living_room_slam
vary:
  - {key: slam.pipeline, values: [lidar_odom, gmaping]}
seeds: [1]
