<mujoco model="mecanum">
  <worldbody>
    <body name="base" pos="0 0 0.04">
      <freejoint name="base"/>
      <wheel name="fl"/>
    </body>
  </worldbody>
</mujoco>
