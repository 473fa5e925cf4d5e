<!--
  Shelf scene (clutter clearing, Table II): shelf board top at z = 0.70 over x 0.30..0.75,
  y -0.45..0.45, back wall at x = 0.75..0.77, side walls at |y| = 0.45..0.47 (0.40 m tall).
  Place bin: open box 0.25 x 0.25 m, walls 0.08 m, bottom surface z = 0.71, centred at
  (0.02, -0.50) on a stand, beside the robot: out of the lanes the hand approaches the shelf in
  (|y| <= 0.35 for x < 0.30; at (0.17, -0.40) its wall stopped the hand short of targets at
  y < -0.2) and back from the shelf's side wall (a held bowl swung into its front edge when the
  bin stood at (0.17, -0.55)); site "place_bin" marks its centre.
  Camera "d435i": behind and above the robot's left shoulder looking at (0.55, 0, 0.70), fovy 42
  (D435i colour VFOV): the closest detection is the front-most object on the approach, and the
  arm, which waits by the bin (scenarios/clutter_shelf.yaml arm.home_palm), does not hide it.
-->
<mujoco model="shelf">
  <include file="../platform.xml"/>
  <statistic center="0.45 -0.1 0.8" extent="1.2"/>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.65 0.8" rgb2="0.1 0.1 0.15"
             width="256" height="256"/>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.32 0.34 0.37" rgb2="0.26 0.28 0.30"
             width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8" reflectance="0.05"/>
    <material name="shelf_mat" rgba="0.85 0.84 0.80 1"/>
    <material name="bin_mat" rgba="0.20 0.45 0.75 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="0.8 -0.6 2.4" dir="-0.2 0.25 -1" directional="true" diffuse="0.7 0.7 0.7"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" pos="-0.5 0.8 2.0" dir="0.4 -0.3 -1" directional="true" diffuse="0.3 0.3 0.3"
           specular="0 0 0" castshadow="false"/>
    <geom name="floor" type="plane" size="3 3 0.05" material="floor_mat" contype="4" conaffinity="1"/>

    <!-- shelf: cabinet below the board, board, back wall, side walls -->
    <geom name="shelf_cabinet" type="box" size="0.225 0.45 0.335" pos="0.525 0 0.335" material="shelf_mat"/>
    <geom name="shelf_board" type="box" size="0.225 0.45 0.015" pos="0.525 0 0.685" material="shelf_mat" friction="0.4 0.005 0.0001" priority="2"/>
    <geom name="shelf_back" type="box" size="0.01 0.47 0.215" pos="0.76 0 0.885" material="shelf_mat"/>
    <geom name="shelf_side_l" type="box" size="0.235 0.01 0.215" pos="0.535 0.46 0.885" material="shelf_mat"/>
    <geom name="shelf_side_r" type="box" size="0.235 0.01 0.215" pos="0.535 -0.46 0.885" material="shelf_mat"/>

    <!-- place bin on its stand -->
    <geom name="bin_stand" type="box" size="0.09 0.09 0.35" pos="0.02 -0.50 0.35" material="shelf_mat"/>
    <geom name="bin_bottom" type="box" size="0.125 0.125 0.005" pos="0.02 -0.50 0.705" material="bin_mat" friction="0.4 0.005 0.0001" priority="2"/>
    <geom name="bin_wall_xp" type="box" size="0.005 0.125 0.04" pos="0.14 -0.50 0.74" material="bin_mat"/>
    <geom name="bin_wall_xn" type="box" size="0.005 0.125 0.04" pos="-0.10 -0.50 0.74" material="bin_mat"/>
    <geom name="bin_wall_yp" type="box" size="0.115 0.005 0.04" pos="0.02 -0.38 0.74" material="bin_mat"/>
    <geom name="bin_wall_yn" type="box" size="0.115 0.005 0.04" pos="0.02 -0.62 0.74" material="bin_mat"/>
    <site name="place_bin" pos="0.02 -0.50 0.71" size="0.005" rgba="0 0.6 1 0.5" group="4"/>

    <camera name="d435i" pos="-0.05 0.20 1.40" xyaxes="-0.3162 -0.9487 0 0.7039 -0.2346 0.6704" fovy="42"/>
    <camera name="front" pos="-0.30 0.80 1.50" xyaxes="-0.7282 -0.6853 0 0.3705 -0.3937 0.8413" fovy="45"/>
    <camera name="overview" pos="1.5 -1.2 1.7" xyaxes="0.7234 0.6905 0 -0.3517 0.3684 0.8606" fovy="45"/>
  </worldbody>
</mujoco>
