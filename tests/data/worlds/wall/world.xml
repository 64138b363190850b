<!-- A floor and one wall whose face is the plane x = 2.64, facing the robot at the origin. -->
<mujoco model="wall">
  <statistic extent="10" center="0 0 1"/>
  <worldbody>
    <light name="sun" pos="0 0 6" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="20 20 0.1" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>
    <geom name="wall" type="box" pos="2.74 0 1.5" size="0.1 6 1.5" rgba="0.8 0.8 0.8 1" contype="2" conaffinity="2"/>
  </worldbody>
</mujoco>
