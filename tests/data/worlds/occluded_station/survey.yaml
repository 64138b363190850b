control_points:
  - {name: CP_hidden, x: 3.0, y: 0.0, z: 0.3}
stations:
  - {name: TS1, x: -3.0, y: 0.0, z: 0.5, zero_azimuth: 0.0}
