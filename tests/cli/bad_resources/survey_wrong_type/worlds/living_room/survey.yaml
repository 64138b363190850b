control_points: CP1 CP2 CP3
stations:
  - {name: TS1, x: 5.2, y: 3.4, z: 1.6}
