# expect: the scenario rejects the combination physics.dt=0.008, sensors.lidar2d.rate=200
# Each value is valid alone; a 200 Hz lidar is faster than a 125 Hz physics step.
scenario: living_room_slam
vary:
  - {key: physics.dt, values: [0.002, 0.008]}
  - {key: sensors.lidar2d.rate, values: [16, 200]}
seeds: [1]
