<!--
  Gripper bodies (fragment): included by arm.xml INSIDE body link7 (frame = wrist centre).
  Cables, finger motors and ToF sensors are in gripper_drive.xml (they must sit at the top
  level of the model, so they cannot live in a file that is included inside a body).

  Gripper frame = site "palm": wrist centre + (0.097, 0, 0), x forward (approach), y towards
  the LEFT finger, z up. Nothing but the fingers is ahead of the palm plane (x_palm > 0).
  Finger base (abduction axis, y) at palm + (0, +-0.0565, 0); then MCP at +0.0185 x, PIP at
  +0.050, DIP at +0.040, fingertip sphere centre at +0.0325 (distal body frame).
  Flexion axes: left (0,0,-1), right (0,0,1): positive flexion closes both fingers.
  Masses and inertias per link are the group's public hand model's (saloutos/brl_gripper,
  hand.xml: mcr, mcp, pip, dip + dip_tip): base 0.0107 + proximal 0.0118 + middle 0.0106 +
  distal 0.0283 = 0.0614 kg per finger (the distal centre of mass on the link's axis, so both
  fingers stay mirror images). Joint ranges are hand.xml's too: abduction +-1, MCP, PIP and
  DIP +-pi/2 rad.
-->
<mujoco>
  <site name="palm" pos="0.097 0 0" size="0.005" rgba="1 1 0 0.8"/>
  <!-- hand close-up for videos and the viewer: mode "track" keeps the world offset this pose has
       at qpos0 (link7's frame is the world's there), so the camera follows the palm without
       turning with the wrist. It looks from front-right-above at the finger workspace and the
       object ahead of it (palm + 0.10 m). Cameras have no physics: trials are unchanged. -->
  <camera name="hand" mode="track" pos="0.32 -0.40 0.22" xyaxes="0.958 0.287 0 -0.147 0.492 0.858"
          fovy="45"/>
  <!-- palm ToF on the palm sensor block's face, 21 mm ahead of the abduction axes (the group's
       public hand model: palm_tof at x = 0.118 against finger bases at x = 0.097) -->
  <site name="tof_palm" class="tof" pos="0.118 0 0" zaxis="1 0 0"/>
  <geom name="wrist_roll_motor" class="arm_housing" type="cylinder" size="0.026 0.021"
        pos="0.046 0 0" zaxis="1 0 0"/>
  <!-- palm plate: x in [0.067, 0.097] (wrist frame) = [-0.03, 0] in the palm frame -->
  <geom name="palm_plate" type="box" size="0.015 0.07 0.03" pos="0.082 0 0" rgba="0.30 0.32 0.36 1"/>
  <!-- palm sensor block between the finger bases: x in [0, 0.021] (palm frame), 59 mm wide, 30 mm
       tall (the public model's two palm FSR pads, 29.3 mm x 29.6 mm each, side by side) -->
  <geom name="palm_sensor_block" type="box" size="0.0105 0.0295 0.015" pos="0.1075 0 0"
        rgba="0.45 0.47 0.52 1"/>

  <!-- ============================ LEFT finger (+y) ============================ -->
  <body name="l_base" pos="0.097 0.0565 0" childclass="finger">
    <inertial pos="0.0074427 0 0" quat="0.707107 -0.000458825 0.000458825 0.707107" mass="0.010716" diaginertia="6.50791e-07 4.9487e-07 3.46479e-07"/>
    <joint name="l_abd" axis="0 1 0" range="-1.0 1.0"/>
    <geom name="l_base_link" fromto="0 0 0 0.0185 0 0"/>
    <body name="l_proximal" pos="0.0185 0 0">
      <inertial pos="0.015541 0 0" quat="0 0.707107 0 0.707107" mass="0.011831" diaginertia="1.0186e-06 8.576e-07 2.7094e-07"/>
      <joint name="l_mcp" axis="0 0 -1" range="-1.5708 1.5708"/>
      <geom name="l_proximal_link" fromto="0 0 0 0.050 0 0"/>
      <body name="l_middle" pos="0.050 0 0">
        <inertial pos="0.012348 0 0" quat="0 0.707107 0 0.707107" mass="0.010593" diaginertia="6.35e-07 4.7964e-07 2.2485e-07"/>
        <joint name="l_pip" axis="0 0 -1" range="-1.5708 1.5708"/>
        <geom name="l_middle_link" fromto="0 0 0 0.040 0 0"/>
        <body name="l_distal" pos="0.040 0 0">
          <inertial pos="0.02239 0 0" quat="0.559785 0.00180072 -0.00151435 0.828635" mass="0.028278" diaginertia="1.18481e-06 1.169e-06 9.71445e-07"/>
          <joint name="l_dip" axis="0 0 -1" range="-1.5708 1.5708"/>
          <geom name="l_distal_link" fromto="0 0 0 0.0225 0 0"/>
          <geom name="l_tip" class="fingertip" pos="0.0325 0 0"/>
          <!-- fingertip sensor frame: x_f = +x_link, z_f = inward = -y_link, y_f = +z_link -->
          <site name="l_tip_site" pos="0.0325 0 0" xyaxes="1 0 0 0 0 1"/>
          <site name="tof_l_out" class="tof" pos="0.0325 0.010 0" zaxis="0 1 0"/>
          <!-- the forward ray where the group's public hand model has its forward ToFs (hand.xml
               l_dip_tof1/3: 35 mm along the distal link, 8 mm to its outer side) -->
          <site name="tof_l_fwd" class="tof" pos="0.035 0.008 0" zaxis="1 0 0"/>
          <site name="tof_l_in"  class="tof" pos="0.0325 -0.010 0" zaxis="0 -1 0"/>
        </body>
      </body>
    </body>
  </body>

  <!-- ============================ RIGHT finger (-y) =========================== -->
  <body name="r_base" pos="0.097 -0.0565 0" childclass="finger">
    <inertial pos="0.0074427 0 0" quat="0.707107 -0.000458825 0.000458825 0.707107" mass="0.010716" diaginertia="6.50791e-07 4.9487e-07 3.46479e-07"/>
    <joint name="r_abd" axis="0 1 0" range="-1.0 1.0"/>
    <geom name="r_base_link" fromto="0 0 0 0.0185 0 0"/>
    <body name="r_proximal" pos="0.0185 0 0">
      <inertial pos="0.015541 0 0" quat="0 0.707107 0 0.707107" mass="0.011831" diaginertia="1.0186e-06 8.576e-07 2.7094e-07"/>
      <joint name="r_mcp" axis="0 0 1" range="-1.5708 1.5708"/>
      <geom name="r_proximal_link" fromto="0 0 0 0.050 0 0"/>
      <body name="r_middle" pos="0.050 0 0">
        <inertial pos="0.012348 0 0" quat="0 0.707107 0 0.707107" mass="0.010593" diaginertia="6.35e-07 4.7964e-07 2.2485e-07"/>
        <joint name="r_pip" axis="0 0 1" range="-1.5708 1.5708"/>
        <geom name="r_middle_link" fromto="0 0 0 0.040 0 0"/>
        <body name="r_distal" pos="0.040 0 0">
          <inertial pos="0.02239 0 0" quat="0.559785 0.00180072 -0.00151435 0.828635" mass="0.028278" diaginertia="1.18481e-06 1.169e-06 9.71445e-07"/>
          <joint name="r_dip" axis="0 0 1" range="-1.5708 1.5708"/>
          <geom name="r_distal_link" fromto="0 0 0 0.0225 0 0"/>
          <geom name="r_tip" class="fingertip" pos="0.0325 0 0"/>
          <!-- fingertip sensor frame: x_f = +x_link, z_f = inward = +y_link, y_f = -z_link -->
          <site name="r_tip_site" pos="0.0325 0 0" xyaxes="1 0 0 0 0 -1"/>
          <site name="tof_r_out" class="tof" pos="0.0325 -0.010 0" zaxis="0 -1 0"/>
          <site name="tof_r_fwd" class="tof" pos="0.035 -0.008 0" zaxis="1 0 0"/>
          <site name="tof_r_in"  class="tof" pos="0.0325 0.010 0" zaxis="0 1 0"/>
        </body>
      </body>
    </body>
  </body>
</mujoco>
