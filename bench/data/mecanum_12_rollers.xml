<!-- Baseline for bench/physics_bench: generate_mjcf.py with ROLLERS=12 (the reference model of DESIGN.md). -->
<mujoco model="mecanum">
  <default>
    <default class="mecanum">
      <geom group="3" contype="2" conaffinity="0" rgba="0.2 0.3 0.8 1"/>
      <default class="roller">
        <geom type="sphere" contype="1" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
        <joint type="hinge" damping="1e-5" armature="2e-6"/>
      </default>
      <default class="hub_visual">
        <geom type="cylinder" euler="90 0 0" contype="0" conaffinity="0" mass="0" rgba="0.7 0.7 0.7 1"/>
      </default>
    </default>
  </default>
  <worldbody>
    <body name="base" childclass="mecanum" pos="0 0 0.04">
      <freejoint name="base"/>
      <inertial pos="0 0 0.03" mass="4.2" diaginertia="0.022 0.035 0.05"/>
      <geom name="chassis" type="box" pos="0 0 0.03" size="0.15 0.115 0.035" mass="0"/>
      <site name="lidar" pos="0.05 0 0.16" size="0.02"/>
      <geom name="lidar_body" type="cylinder" pos="0.05 0 0.13" size="0.035 0.02" mass="0"/>
      <site name="imu" pos="0 0 0.03" size="0.01"/>
      <site name="camera" pos="0.14 0 0.1" euler="0 -90 90" size="0.01"/>
      <camera name="rgbd" pos="0.14 0 0.1" xyaxes="0 -1 0 0 0 1" fovy="45"/>
      <site name="prism" pos="-0.08 0 0.32" size="0.02"/>
      <geom name="prism_mast" type="cylinder" pos="-0.08 0 0.2" size="0.008 0.12" mass="0"/>
      <body name="fl_hub" pos="0.1 0.145 0">
        <joint name="fl_hub" type="hinge" axis="0 1 0" damping="0.002" armature="0.0005"/>
        <inertial pos="0 0 0" mass="0.12" diaginertia="6e-05 0.0001 6e-05"/>
        <geom class="hub_visual" size="0.0243 0.012"/>
        <body name="fl_roller0" pos="0 0 -0.027">
          <joint class="roller" name="fl_roller0" axis="0.707107 -0.707107 0"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller1" pos="-0.0135 0 -0.0233827">
          <joint class="roller" name="fl_roller1" axis="0.612372 -0.707107 -0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller2" pos="-0.0233827 0 -0.0135">
          <joint class="roller" name="fl_roller2" axis="0.353553 -0.707107 -0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller3" pos="-0.027 0 -1.65327e-18">
          <joint class="roller" name="fl_roller3" axis="4.32978e-17 -0.707107 -0.707107"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller4" pos="-0.0233827 0 0.0135">
          <joint class="roller" name="fl_roller4" axis="-0.353553 -0.707107 -0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller5" pos="-0.0135 0 0.0233827">
          <joint class="roller" name="fl_roller5" axis="-0.612372 -0.707107 -0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller6" pos="-3.30655e-18 0 0.027">
          <joint class="roller" name="fl_roller6" axis="-0.707107 -0.707107 -8.65956e-17"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller7" pos="0.0135 0 0.0233827">
          <joint class="roller" name="fl_roller7" axis="-0.612372 -0.707107 0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller8" pos="0.0233827 0 0.0135">
          <joint class="roller" name="fl_roller8" axis="-0.353553 -0.707107 0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller9" pos="0.027 0 4.95982e-18">
          <joint class="roller" name="fl_roller9" axis="-1.29893e-16 -0.707107 0.707107"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller10" pos="0.0233827 0 -0.0135">
          <joint class="roller" name="fl_roller10" axis="0.353553 -0.707107 0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fl_roller11" pos="0.0135 0 -0.0233827">
          <joint class="roller" name="fl_roller11" axis="0.612372 -0.707107 0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
      </body>
      <body name="fr_hub" pos="0.1 -0.145 0">
        <joint name="fr_hub" type="hinge" axis="0 1 0" damping="0.002" armature="0.0005"/>
        <inertial pos="0 0 0" mass="0.12" diaginertia="6e-05 0.0001 6e-05"/>
        <geom class="hub_visual" size="0.0243 0.012"/>
        <body name="fr_roller0" pos="0 0 -0.027">
          <joint class="roller" name="fr_roller0" axis="0.707107 0.707107 0"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller1" pos="-0.0135 0 -0.0233827">
          <joint class="roller" name="fr_roller1" axis="0.612372 0.707107 -0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller2" pos="-0.0233827 0 -0.0135">
          <joint class="roller" name="fr_roller2" axis="0.353553 0.707107 -0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller3" pos="-0.027 0 -1.65327e-18">
          <joint class="roller" name="fr_roller3" axis="4.32978e-17 0.707107 -0.707107"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller4" pos="-0.0233827 0 0.0135">
          <joint class="roller" name="fr_roller4" axis="-0.353553 0.707107 -0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller5" pos="-0.0135 0 0.0233827">
          <joint class="roller" name="fr_roller5" axis="-0.612372 0.707107 -0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller6" pos="-3.30655e-18 0 0.027">
          <joint class="roller" name="fr_roller6" axis="-0.707107 0.707107 -8.65956e-17"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller7" pos="0.0135 0 0.0233827">
          <joint class="roller" name="fr_roller7" axis="-0.612372 0.707107 0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller8" pos="0.0233827 0 0.0135">
          <joint class="roller" name="fr_roller8" axis="-0.353553 0.707107 0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller9" pos="0.027 0 4.95982e-18">
          <joint class="roller" name="fr_roller9" axis="-1.29893e-16 0.707107 0.707107"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller10" pos="0.0233827 0 -0.0135">
          <joint class="roller" name="fr_roller10" axis="0.353553 0.707107 0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="fr_roller11" pos="0.0135 0 -0.0233827">
          <joint class="roller" name="fr_roller11" axis="0.612372 0.707107 0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
      </body>
      <body name="rl_hub" pos="-0.1 0.145 0">
        <joint name="rl_hub" type="hinge" axis="0 1 0" damping="0.002" armature="0.0005"/>
        <inertial pos="0 0 0" mass="0.12" diaginertia="6e-05 0.0001 6e-05"/>
        <geom class="hub_visual" size="0.0243 0.012"/>
        <body name="rl_roller0" pos="0 0 -0.027">
          <joint class="roller" name="rl_roller0" axis="0.707107 0.707107 0"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller1" pos="-0.0135 0 -0.0233827">
          <joint class="roller" name="rl_roller1" axis="0.612372 0.707107 -0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller2" pos="-0.0233827 0 -0.0135">
          <joint class="roller" name="rl_roller2" axis="0.353553 0.707107 -0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller3" pos="-0.027 0 -1.65327e-18">
          <joint class="roller" name="rl_roller3" axis="4.32978e-17 0.707107 -0.707107"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller4" pos="-0.0233827 0 0.0135">
          <joint class="roller" name="rl_roller4" axis="-0.353553 0.707107 -0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller5" pos="-0.0135 0 0.0233827">
          <joint class="roller" name="rl_roller5" axis="-0.612372 0.707107 -0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller6" pos="-3.30655e-18 0 0.027">
          <joint class="roller" name="rl_roller6" axis="-0.707107 0.707107 -8.65956e-17"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller7" pos="0.0135 0 0.0233827">
          <joint class="roller" name="rl_roller7" axis="-0.612372 0.707107 0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller8" pos="0.0233827 0 0.0135">
          <joint class="roller" name="rl_roller8" axis="-0.353553 0.707107 0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller9" pos="0.027 0 4.95982e-18">
          <joint class="roller" name="rl_roller9" axis="-1.29893e-16 0.707107 0.707107"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller10" pos="0.0233827 0 -0.0135">
          <joint class="roller" name="rl_roller10" axis="0.353553 0.707107 0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rl_roller11" pos="0.0135 0 -0.0233827">
          <joint class="roller" name="rl_roller11" axis="0.612372 0.707107 0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
      </body>
      <body name="rr_hub" pos="-0.1 -0.145 0">
        <joint name="rr_hub" type="hinge" axis="0 1 0" damping="0.002" armature="0.0005"/>
        <inertial pos="0 0 0" mass="0.12" diaginertia="6e-05 0.0001 6e-05"/>
        <geom class="hub_visual" size="0.0243 0.012"/>
        <body name="rr_roller0" pos="0 0 -0.027">
          <joint class="roller" name="rr_roller0" axis="0.707107 -0.707107 0"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller1" pos="-0.0135 0 -0.0233827">
          <joint class="roller" name="rr_roller1" axis="0.612372 -0.707107 -0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller2" pos="-0.0233827 0 -0.0135">
          <joint class="roller" name="rr_roller2" axis="0.353553 -0.707107 -0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller3" pos="-0.027 0 -1.65327e-18">
          <joint class="roller" name="rr_roller3" axis="4.32978e-17 -0.707107 -0.707107"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller4" pos="-0.0233827 0 0.0135">
          <joint class="roller" name="rr_roller4" axis="-0.353553 -0.707107 -0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller5" pos="-0.0135 0 0.0233827">
          <joint class="roller" name="rr_roller5" axis="-0.612372 -0.707107 -0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller6" pos="-3.30655e-18 0 0.027">
          <joint class="roller" name="rr_roller6" axis="-0.707107 -0.707107 -8.65956e-17"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller7" pos="0.0135 0 0.0233827">
          <joint class="roller" name="rr_roller7" axis="-0.612372 -0.707107 0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller8" pos="0.0233827 0 0.0135">
          <joint class="roller" name="rr_roller8" axis="-0.353553 -0.707107 0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller9" pos="0.027 0 4.95982e-18">
          <joint class="roller" name="rr_roller9" axis="-1.29893e-16 -0.707107 0.707107"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller10" pos="0.0233827 0 -0.0135">
          <joint class="roller" name="rr_roller10" axis="0.353553 -0.707107 0.612372"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
        <body name="rr_roller11" pos="0.0135 0 -0.0233827">
          <joint class="roller" name="rr_roller11" axis="0.612372 -0.707107 0.353553"/>
          <inertial pos="0 0 0" mass="0.006" diaginertia="4.056e-07 4.056e-07 4.056e-07"/>
          <geom class="roller" size="0.013"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity name="fl" joint="fl_hub" kv="1.0" ctrllimited="true" ctrlrange="-35 35" forcelimited="true" forcerange="-1.5 1.5"/>
    <velocity name="fr" joint="fr_hub" kv="1.0" ctrllimited="true" ctrlrange="-35 35" forcelimited="true" forcerange="-1.5 1.5"/>
    <velocity name="rl" joint="rl_hub" kv="1.0" ctrllimited="true" ctrlrange="-35 35" forcelimited="true" forcerange="-1.5 1.5"/>
    <velocity name="rr" joint="rr_hub" kv="1.0" ctrllimited="true" ctrlrange="-35 35" forcelimited="true" forcerange="-1.5 1.5"/>
  </actuator>
</mujoco>
