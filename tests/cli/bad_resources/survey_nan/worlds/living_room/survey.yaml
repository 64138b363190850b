control_points:
  - {name: CP1, x: .nan, y: 4.0, z: 1.2}
stations:
  - {name: TS1, x: 5.2, y: 3.4, z: 1.6}
