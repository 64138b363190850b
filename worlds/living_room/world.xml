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
    <!-- Everything but the floor: one static body, so collision pruning can keep the
         rollers (which only meet the floor) from being paired with every wall. -->
    <body name="structure">

      <!-- outer walls -->
      <geom name="wall_south" type="box" pos="5 0 1.2" size="5.05 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_north" type="box" pos="5 8 1.2" size="5.05 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_west" type="box" pos="0 4 1.2" size="0.05 4.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_east" type="box" pos="10 4 1.2" size="0.05 4.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>

      <!-- hallway wall with door A (x 0.5-1.4), door B (x 3.2-4.2), a jog at x 6.8 and door C (x 8.6-9.5) -->
      <geom name="hall_wall_1" type="box" pos="0.275 6.2 1.2" size="0.225 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="hall_wall_2" type="box" pos="2.3 6.2 1.2" size="0.9 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="hall_wall_3" type="box" pos="5.525 6.2 1.2" size="1.325 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="hall_jog" type="box" pos="6.8 5.8 1.2" size="0.05 0.45 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="hall_wall_4" type="box" pos="7.675 5.4 1.2" size="0.925 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="hall_wall_5" type="box" pos="9.725 5.4 1.2" size="0.225 0.05 1.2" material="wall_mat" contype="2" conaffinity="2"/>

      <!-- door frames: posts that stand proud of the wall, and a lintel above the lidar -->
      <geom name="door_a_post_w" type="box" pos="0.55 6.2 1.05" size="0.05 0.1 1.05" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_a_post_e" type="box" pos="1.35 6.2 1.05" size="0.05 0.1 1.05" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_a_lintel" type="box" pos="0.95 6.2 2.2" size="0.45 0.05 0.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_b_post_w" type="box" pos="3.25 6.2 1.05" size="0.05 0.1 1.05" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_b_post_e" type="box" pos="4.15 6.2 1.05" size="0.05 0.1 1.05" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_b_lintel" type="box" pos="3.7 6.2 2.2" size="0.5 0.05 0.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_c_post_w" type="box" pos="8.65 5.4 1.05" size="0.05 0.1 1.05" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_c_post_e" type="box" pos="9.45 5.4 1.05" size="0.05 0.1 1.05" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_c_lintel" type="box" pos="9.05 5.4 2.2" size="0.45 0.05 0.2" material="wall_mat" contype="2" conaffinity="2"/>

      <!-- kitchen partition with a door (y 2.0-3.0), open north of y 3.6 -->
      <geom name="kitchen_wall_1" type="box" pos="7.6 1.025 1.2" size="0.05 0.975 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="kitchen_wall_2" type="box" pos="7.6 3.3 1.2" size="0.05 0.3 1.2" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="kitchen_post_s" type="box" pos="7.6 2.05 1.05" size="0.1 0.05 1.05" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="kitchen_post_n" type="box" pos="7.6 2.95 1.05" size="0.1 0.05 1.05" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="kitchen_lintel" type="box" pos="7.6 2.5 2.2" size="0.05 0.5 0.2" material="wall_mat" contype="2" conaffinity="2"/>

      <!-- living area furniture -->
      <geom name="sofa" type="box" pos="2.3 4.7 0.4" size="0.9 0.45 0.4" material="fabric_mat" contype="2" conaffinity="2"/>
      <geom name="coffee_table_top" type="box" pos="2.2 3.3 0.42" size="0.5 0.3 0.02" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="coffee_table_leg_1" type="box" pos="1.775 3.075 0.2" size="0.025 0.025 0.2" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="coffee_table_leg_2" type="box" pos="2.625 3.075 0.2" size="0.025 0.025 0.2" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="coffee_table_leg_3" type="box" pos="1.775 3.525 0.2" size="0.025 0.025 0.2" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="coffee_table_leg_4" type="box" pos="2.625 3.525 0.2" size="0.025 0.025 0.2" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="tv_stand" type="box" pos="2.2 0.3 0.25" size="0.8 0.2 0.25" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="tv" type="box" pos="2.2 0.25 0.85" size="0.6 0.03 0.35" rgba="0.1 0.1 0.1 1" contype="2" conaffinity="2"/>
      <geom name="armchair" type="box" pos="4.5 4.8 0.4" size="0.4 0.4 0.4" euler="0 0 15" material="fabric_mat" contype="2" conaffinity="2"/>
      <geom name="side_table" type="cylinder" pos="5.5 2.5 0.3" size="0.3 0.3" material="white_mat" contype="2" conaffinity="2"/>
      <geom name="bookshelf" type="box" pos="0.25 2.5 0.9" size="0.2 0.8 0.9" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="plant_pot_1" type="cylinder" pos="6.8 0.5 0.25" size="0.2 0.25" material="plant_mat" contype="2" conaffinity="2"/>
      <geom name="plant_pot_2" type="cylinder" pos="6.3 5.75 0.25" size="0.18 0.25" material="plant_mat" contype="2" conaffinity="2"/>
      <geom name="floor_lamp" type="capsule" pos="5.9 4.9 0.8" size="0.04 0.75" material="white_mat" contype="2" conaffinity="2"/>

      <!-- kitchen -->
      <geom name="counter" type="box" pos="8.8 0.35 0.45" size="1.15 0.3 0.45" material="white_mat" contype="2" conaffinity="2"/>
      <geom name="dining_table_top" type="box" pos="8.8 2.3 0.74" size="0.6 0.4 0.02" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="dining_table_leg_1" type="box" pos="8.275 2.025 0.37" size="0.025 0.025 0.37" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="dining_table_leg_2" type="box" pos="9.325 2.025 0.37" size="0.025 0.025 0.37" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="dining_table_leg_3" type="box" pos="8.275 2.575 0.37" size="0.025 0.025 0.37" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="dining_table_leg_4" type="box" pos="9.325 2.575 0.37" size="0.025 0.025 0.37" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="chair_1" type="box" pos="8.5 1.55 0.23" size="0.2 0.2 0.23" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="chair_2" type="box" pos="9.1 3.05 0.23" size="0.2 0.2 0.23" material="wood_mat" contype="2" conaffinity="2"/>

      <!-- hallway -->
      <geom name="shoe_cabinet" type="box" pos="1.5 7.8 0.5" size="0.6 0.15 0.5" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="console" type="box" pos="5.5 7.8 0.4" size="0.5 0.15 0.4" material="white_mat" contype="2" conaffinity="2"/>
      <geom name="wardrobe" type="box" pos="8.0 7.65 0.9" size="0.4 0.25 0.9" material="wood_mat" contype="2" conaffinity="2"/>
      <geom name="umbrella_stand" type="box" pos="9.6 6.0 0.3" size="0.1 0.1 0.3" material="frame_mat" contype="2" conaffinity="2"/>
    </body>
  </worldbody>
</mujoco>
