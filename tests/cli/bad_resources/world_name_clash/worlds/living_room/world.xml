<mujoco model="living_room">
  <worldbody>
    <geom name="floor" type="plane" size="7 6 0.1" contype="1" conaffinity="1"/>
    <body name="base" pos="3 3 0.2">
      <geom type="box" size="0.2 0.2 0.2" contype="2" conaffinity="2"/>
    </body>
  </worldbody>
</mujoco>
