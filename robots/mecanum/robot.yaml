# Kinematic and electrical facts of the Mecanum robot in robot.xml (keep in step with
# generate_mjcf.py). Units: metres, radians, seconds.
name: mecanum
mjcf: robot.xml
base_body: base            # ground truth is the pose of this body's frame (axle height, centre)
wheel_radius: 0.04
lx: 0.10                   # half wheelbase
ly: 0.145                  # half track
ticks_per_rev: 1320        # 520 gear motor: 11 PPR Hall encoder x 4 edges x 30:1 gearbox
max_wheel_speed: 35.0      # rad/s, matches the actuator ctrlrange
wheels:                    # hub joint and actuator per wheel, in slamsim's wheel order
  - {name: front_left, joint: fl_hub, actuator: fl}
  - {name: front_right, joint: fr_hub, actuator: fr}
  - {name: rear_left, joint: rl_hub, actuator: rl}
  - {name: rear_right, joint: rr_hub, actuator: rr}
mounts:                    # sites in robot.xml that sensors attach to
  lidar: lidar
  imu: imu
  camera: camera
  prism: prism
  lidar3d: lidar3d         # spinning 3D lidar on the mast
  rosette: rosette         # forward-looking rosette lidar on the mast
