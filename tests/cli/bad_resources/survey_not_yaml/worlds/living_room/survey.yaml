control_points: [{name: CP1, x: 9.95, y: 4.0, z: 1.2}
stations:
