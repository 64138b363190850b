<mujoco model="living_room">
  <worldbody>
    <geom name="floor" type="plane" size="7 6 0.1" contype="1" conaffinity="1"/>
    <geom name="statue" type="mesh" mesh="statue" pos="3 3 0"/>
  </worldbody>
</mujoco>
