# expect: seeds are varied by `seeds:`
scenario: living_room_slam
vary:
  - {key: seed, values: [1, 2]}
seeds: [1]
