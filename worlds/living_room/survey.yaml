# Surveyed control points (markers on wall faces) and the total-station setup of the living
# room, in the world frame (m). The station stands in the open centre, instrument 1.6 m high,
# high enough to see the robot's prism over the furniture for most of the default loop.
control_points:
  - {name: CP1, x: 9.95, y: 4.0, z: 1.2}    # east wall
  - {name: CP2, x: 5.0, y: 0.05, z: 1.2}    # south wall
  - {name: CP3, x: 0.05, y: 4.0, z: 1.2}    # west wall, above the sofa
  - {name: CP4, x: 2.3, y: 6.15, z: 1.2}    # hallway wall, living-room side
stations:
  - {name: TS1, x: 5.2, y: 3.4, z: 1.6, zero_azimuth: 1.5707963}   # Hz = 0 points north (+y)
