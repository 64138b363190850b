<mujoco model="mecanum">
  <worldbody>
    <body name="base" pos="0 0 0.04">
      <freejoint name="base"/>
      <geom name="chassis" type="box" size="0.15 0.115 0.035" mass="nan"/>
    </body>
  </worldbody>
</mujoco>
