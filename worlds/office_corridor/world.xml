<!-- Office corridor, 36 m long and 2 m wide, with seven recessed side doors: the classic
     degenerate case for 2D scan matching, whose scans look alike along the corridor axis. -->
<mujoco model="office_corridor">
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.5 0.5 0.52" rgb2="0.46 0.46 0.48" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="60 4"/>
    <material name="wall_mat" rgba="0.85 0.85 0.8 1"/>
    <material name="door_mat" rgba="0.5 0.35 0.2 1"/>
    <material name="frame_mat" rgba="0.4 0.4 0.42 1"/>
  </asset>
  <statistic extent="40" center="18 1 1"/>
  <worldbody>
    <light name="sun" pos="18 1 6" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" pos="18 1 0" size="20 3 0.1" material="floor_mat" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>
    <!-- Everything but the floor: one static body, so collision pruning can keep the
         rollers (which only meet the floor) from being paired with every wall. -->
    <body name="structure">
      <geom name="wall_south_1" type="box" pos="4.250 0.000 1.200" size="4.300 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_south_2" type="box" pos="14.000 0.000 1.200" size="4.550 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_south_3" type="box" pos="23.500 0.000 1.200" size="4.050 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_south_4" type="box" pos="32.250 0.000 1.200" size="3.800 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_1" type="box" pos="9.000 -0.250 1.000" size="0.450 0.050 1.000" material="door_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_1_jamb_w" type="box" pos="8.600 -0.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_1_jamb_e" type="box" pos="9.400 -0.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_1_lintel" type="box" pos="9.000 0.000 2.200" size="0.450 0.050 0.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_2" type="box" pos="19.000 -0.250 1.000" size="0.450 0.050 1.000" material="door_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_2_jamb_w" type="box" pos="18.600 -0.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_2_jamb_e" type="box" pos="19.400 -0.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_2_lintel" type="box" pos="19.000 0.000 2.200" size="0.450 0.050 0.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_3" type="box" pos="28.000 -0.250 1.000" size="0.450 0.050 1.000" material="door_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_3_jamb_w" type="box" pos="27.600 -0.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_3_jamb_e" type="box" pos="28.400 -0.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_south_3_lintel" type="box" pos="28.000 0.000 2.200" size="0.450 0.050 0.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_north_1" type="box" pos="2.250 2.000 1.200" size="2.300 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_north_2" type="box" pos="9.000 2.000 1.200" size="3.550 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_north_3" type="box" pos="18.500 2.000 1.200" size="5.050 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_north_4" type="box" pos="27.500 2.000 1.200" size="3.050 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="wall_north_5" type="box" pos="33.750 2.000 1.200" size="2.300 0.050 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_1" type="box" pos="5.000 2.250 1.000" size="0.450 0.050 1.000" material="door_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_1_jamb_w" type="box" pos="4.600 2.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_1_jamb_e" type="box" pos="5.400 2.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_1_lintel" type="box" pos="5.000 2.000 2.200" size="0.450 0.050 0.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_2" type="box" pos="13.000 2.250 1.000" size="0.450 0.050 1.000" material="door_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_2_jamb_w" type="box" pos="12.600 2.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_2_jamb_e" type="box" pos="13.400 2.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_2_lintel" type="box" pos="13.000 2.000 2.200" size="0.450 0.050 0.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_3" type="box" pos="24.000 2.250 1.000" size="0.450 0.050 1.000" material="door_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_3_jamb_w" type="box" pos="23.600 2.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_3_jamb_e" type="box" pos="24.400 2.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_3_lintel" type="box" pos="24.000 2.000 2.200" size="0.450 0.050 0.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_4" type="box" pos="31.000 2.250 1.000" size="0.450 0.050 1.000" material="door_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_4_jamb_w" type="box" pos="30.600 2.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_4_jamb_e" type="box" pos="31.400 2.125 1.000" size="0.050 0.075 1.000" material="frame_mat" contype="2" conaffinity="2"/>
      <geom name="door_north_4_lintel" type="box" pos="31.000 2.000 2.200" size="0.450 0.050 0.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="end_west" type="box" pos="0.000 1.000 1.200" size="0.050 1.300 1.200" material="wall_mat" contype="2" conaffinity="2"/>
      <geom name="end_east" type="box" pos="36.000 1.000 1.200" size="0.050 1.300 1.200" material="wall_mat" contype="2" conaffinity="2"/>
    </body>
  </worldbody>
</mujoco>
