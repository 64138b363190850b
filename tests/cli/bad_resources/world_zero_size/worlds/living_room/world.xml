<mujoco model="living_room">
  <worldbody>
    <geom name="floor" type="plane" size="7 6 0.1" contype="1" conaffinity="1"/>
    <geom name="wall" type="box" pos="5 0 1.2" size="5 0 1.2"/>
  </worldbody>
</mujoco>
