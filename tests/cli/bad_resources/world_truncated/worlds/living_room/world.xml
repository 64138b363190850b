<!-- Living room, about 10 x 8 m: a large open centre with furniture, an irregular hallway
     along the north side reached through two door frames, and a kitchen behind a partition
     in the south-east. Walls are 0.1 m thick and 2.4 m high. Axis-aligned faces lie on the
     5 cm grid of the ground-truth floor plan, so the plan is exact for them. Static geoms use contype 2 so
     the robot's chassis collides with them; only the floor (contype 1) carries the rollers. -->
<mujoco model="living_room">
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.62 0.55 0.45" rgb2="0.55 0.48 0.4" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="20 16"/>
    <material name="wall_mat" rgba="0.9 0.88 0.82 1"/>
    <material name="frame_mat" rgba="0.55 0.4 0.25 1"/>
    <material name="wood_mat" rgba="0.6 0.45 0.3 1"/>
    <material name="fabric_mat" rgba="0.35 0.4 0.55 1"/>
    <material name="white_mat" rgba="0.95 0.95 0.95 1"/>
    <material name="plant_mat" rgba="0.3 0.55 0.3 1"/>
  </asset>
  <statistic extent="12" center="5 4 1"/>
  <worldbody>
    <light name="sun" pos="5 4 6" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" pos="5 4 0" size="7 6 0.1" material="floor_mat" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>

    <!-- outer walls -->
    <geom name="wall_south" type="box" pos="5 0 1.2" size="5.05 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
    <geom name="wall_north" type="box" pos="5 8 1.2" size="5.05 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
    <geom name="wall_west" type="box" pos="0 4 1.2" size="0.05 4.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
    <geom name="wall_east" type="box" pos="10 4 1.2" size="0.05 4.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>

    <!-- hallway wall with door A (x 0.5-1.4), door B (x 3.2-4.2), a jog at x 6.8 and door C (x 8.6-9.5) -->
    <geom name="hall_wall_1" type="box" pos="0.275 6.2 1.2" size="0.225 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
    <geom name="hall_wall_2" type="box" pos="2.3 6.2 1.2" size="0.9 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
