# A list where the named obstacles belong.
obstacles:
  - {kind: person, waypoints: [[2.0, 2.0], [4.0, 2.0]]}
