# expect: is not a key path
scenario: living_room_slam
vary:
  - {key: "sensors..lidar2d", values: [1]}
seeds: [1]
