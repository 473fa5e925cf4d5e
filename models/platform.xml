<!--
  reflexgrasp platform: 7-DoF low-inertia arm + two-finger, 4-joint-per-finger cable-driven gripper.
  All numbers follow src/control/platform_geometry.h; see models/README.md for frames and sources.

  This file is NOT a root model: load a scene (models/scenes/*.xml) that includes it.
  MuJoCo 2.2.2 resolves every <include> relative to the directory of the ROOT file, so the
  include names below resolve either in models/ (root file in models/) or through the
  one-line forwarding stubs in models/scenes/ (root file in models/scenes/).
  No <keyframe> here: scenes compose several files (home pose: see README.md).
-->
<mujoco model="reflexgrasp_platform">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
  </visual>

  <default>
    <!-- Everything not in class "robot" (environment, objects) keeps the MuJoCo defaults:
         contype=1 conaffinity=1 (bit 0 = "world"). -->
    <default class="robot">
      <!-- robot geoms: contype bit 1, conaffinity bit 0 -> collide with the world/objects
           (their contype has bit 0) but never with each other (2 & 2 is not tested). -->
      <geom contype="2" conaffinity="1" group="1" condim="3" friction="0.6 0.005 0.0001"
            rgba="0.55 0.57 0.62 1"/>
      <site group="4" rgba="1 0.2 0.2 0.8" size="0.003"/>
      <default class="arm_proximal">
        <joint limited="true" armature="0.01" damping="0.5" frictionloss="0.05"/>
      </default>
      <default class="arm_wrist">
        <joint limited="true" armature="0.003" damping="0.1" frictionloss="0.05"/>
      </default>
      <default class="arm_roll">
        <joint limited="true" armature="0.002" damping="0.1" frictionloss="0.05"/>
      </default>
      <default class="arm_housing">
        <geom rgba="0.20 0.21 0.24 1"/>
      </default>
      <default class="finger">
        <joint limited="true" armature="0.0022" damping="0.1" frictionloss="0.04"/>
        <!-- 7075 aluminium; masses are set by explicit <inertial>s, density only matters
             if someone deletes them. Links are capsules of radius 10 mm: the group's own
             primitive stand-ins for its link meshes (hand.xml's commented capsules, 20 mm thick;
             the meshes are 20-24 mm tall). -->
        <geom type="capsule" size="0.010" density="2810" rgba="0.78 0.80 0.83 1"/>
      </default>
      <default class="fingertip">
        <geom type="sphere" size="0.010" condim="4" friction="1.0 0.005 0.0001"
              solref="0.005 1" rgba="0.15 0.15 0.15 1"/>
      </default>
      <default class="tof">
        <site type="sphere" size="0.002" rgba="0.1 0.9 0.1 0.8"/>
      </default>
    </default>
  </default>

  <include file="arm.xml"/>
  <include file="gripper_drive.xml"/>
</mujoco>
