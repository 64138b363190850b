# A person whose speed is misspelt.
obstacles:
  guest: {kind: person, waypoints: [[2.0, 2.0], [4.0, 2.0]], sped: 1.2}
