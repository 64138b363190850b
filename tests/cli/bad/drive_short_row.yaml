# expect: drive.commands[1]: expected a row [t, vx, vy, wz]
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
drive:
  commands: [[0, 0.1, 0, 0], [1, 0.1, 0]]
