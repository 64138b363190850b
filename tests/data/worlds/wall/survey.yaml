control_points:
  - {name: CP1, x: 2.64, y: 1.0, z: 1.0}
stations:
  - {name: TS1, x: -3.0, y: 2.0, z: 1.5, zero_azimuth: 0.3}
