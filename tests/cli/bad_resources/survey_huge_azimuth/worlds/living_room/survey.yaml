control_points:
  - {name: CP1, x: 9.95, y: 4.0, z: 1.2}
stations:
  - {name: TS1, x: 5.2, y: 3.4, z: 1.6, zero_azimuth: 90}
