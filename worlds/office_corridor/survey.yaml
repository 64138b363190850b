# Control points on the corridor walls and a total station at its west end, looking down the
# corridor (instrument 1.5 m high), which sees the robot along all 36 m.
control_points:
  - {name: CP1, x: 10.0, y: 0.05, z: 1.2}
  - {name: CP2, x: 20.0, y: 1.95, z: 1.2}
  - {name: CP3, x: 30.0, y: 0.05, z: 1.2}
  - {name: CP4, x: 35.95, y: 1.0, z: 1.2}
stations:
  - {name: TS1, x: 0.4, y: 1.0, z: 1.5, zero_azimuth: 0.0}
