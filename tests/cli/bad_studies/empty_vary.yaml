# expect: vary: expected a non-empty list of sections
scenario: living_room_slam
vary: []
seeds: [1]
