<!-- A station at (-3, 0, 0.5) and a tall box between it and the robot at the origin. -->
<mujoco model="occluded_station">
  <worldbody>
    <light name="sun" pos="0 0 6" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="20 20 0.1" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>
    <geom name="blocker" type="box" pos="-1.5 0 1.0" size="0.2 0.5 1.0" contype="2" conaffinity="2"/>
  </worldbody>
</mujoco>
