name: mecanum
mjcf: robot.xml
base_body: base            # ground truth is the pose of this body's frame (axle height, centre)
wheel_radius: 0.04
lx: 0.10                   # half wheelbase
ly: 0.145                  # half track
ticks_per_rev: 1320        # 520 gear motor: 11 PPR Hall encoder x 4 edges x 30:1 gearbox
max_wheel_speed: 35.0      # rad/s, matches the actuator ctrlrange
wheels: four
mounts:                    # sites in robot.xml that sensors attach to
  lidar: lidar
  imu: imu
  camera: camera
  prism: prism
