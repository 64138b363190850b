<mujoco model="living_room">
  <worldbody>
    <light name="sun" pos="5 4 6" dir="0 0 -1" directional="true"/>
  </worldbody>
</mujoco>
