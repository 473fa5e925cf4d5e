<!--
  The table scene (a copy of table.xml: MuJoCo 2.2.2 includes only what the scene builder
  composes) plus a deliberately unstable element, for scenarios/sim_fault.yaml: a 1 g
  slider under the table on a spring of absurd stiffness (1e9 N/m, natural period about 6 us,
  against a 1 ms step), pre-loaded by 1 mm. Explicit integration of that spring grows the slider's
  motion about a millionfold per step, so within a few steps MuJoCo raises mjWARN_BADQACC and
  resets mjData: every trial in this scene must end as a recorded simulation fault.
-->
<mujoco model="table_unstable">
  <include file="../platform.xml"/>
  <statistic center="0.45 0 0.8" extent="1.2"/>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.65 0.8" rgb2="0.1 0.1 0.15"
             width="256" height="256"/>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.32 0.34 0.37" rgb2="0.26 0.28 0.30"
             width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8" reflectance="0.05"/>
    <material name="wood" rgba="0.62 0.48 0.34 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="0.8 -0.6 2.4" dir="-0.2 0.25 -1" directional="true" diffuse="0.7 0.7 0.7"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" pos="-0.5 0.8 2.0" dir="0.4 -0.3 -1" directional="true" diffuse="0.3 0.3 0.3"
           specular="0 0 0" castshadow="false"/>
    <geom name="floor" type="plane" size="3 3 0.05" material="floor_mat" contype="4" conaffinity="1"/>

    <geom name="table_top" type="box" size="0.40 0.50 0.025" pos="0.55 0 0.675" material="wood" friction="0.4 0.005 0.0001" priority="2"/>
    <geom name="table_leg1" type="box" size="0.025 0.025 0.325" pos="0.19 0.46 0.325" material="wood" contype="4" conaffinity="1"/>
    <geom name="table_leg2" type="box" size="0.025 0.025 0.325" pos="0.19 -0.46 0.325" material="wood" contype="4" conaffinity="1"/>
    <geom name="table_leg3" type="box" size="0.025 0.025 0.325" pos="0.91 0.46 0.325" material="wood" contype="4" conaffinity="1"/>
    <geom name="table_leg4" type="box" size="0.025 0.025 0.325" pos="0.91 -0.46 0.325" material="wood" contype="4" conaffinity="1"/>

    <site name="grasp_nominal" pos="0.55 0 0.755" size="0.005" rgba="0 0.6 1 0.5" group="4"/>

    <camera name="overview" pos="1.5 -1.1 1.6" xyaxes="0.7234 0.6905 0 -0.3215 0.3368 0.8850" fovy="45"/>
    <camera name="front" pos="1.7 0 1.15" xyaxes="0 1 0 -0.2425 0 0.9701" fovy="40"/>
    <camera name="side" pos="0.55 -1.1 1.0" xyaxes="1 0 0 0 0.179 0.984" fovy="40"/>

    <body name="unstable_slider" pos="0.55 0 0.2">
      <joint name="unstable_spring" type="slide" axis="0 0 1" stiffness="1e9" springref="0.001"
             damping="0"/>
      <geom name="unstable_mass" type="box" size="0.01 0.01 0.01" mass="0.001" contype="0"
            conaffinity="0" rgba="1 0 0 1"/>
    </body>
  </worldbody>
</mujoco>
