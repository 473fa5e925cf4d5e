<!--
  Arm: pedestal + link1..link7 (fragment; included by platform.xml, children of <mujoco>).
  Shoulder centre at world (0, 0, 0.95); zero configuration points along world +x; all body
  frames are aligned with the world at q = 0.
    arm_j1  z  at shoulder      arm_j2  y  at shoulder (+ tilts down)   arm_j3  x  at shoulder
    arm_j4  y  at shoulder + 0.30 x (link3)
    arm_j5  y, arm_j6 z, arm_j7 x  at wrist = elbow + 0.30 x (link4)  ->  R_4_7 = Ry Rz Rx
  Inertials: ArmGeometry::link_mass / link_com of platform_geometry.h, except link7, which holds
  only the wrist-roll actuator, the palm and the finger drives (1.07716 kg); the two fingers
  (2 x 0.0614 kg, the public hand model's links) are child bodies.
  link7's COM is placed so that the whole gripper (link7 subtree, fingers straight) has its
  1.2 kg at link_com[6] = (0.085, 0, 0), as the controller's lumped model assumes.
-->
<mujoco>
  <worldbody>
    <!-- pedestal: part of the robot class (does not collide with the arm, does with objects) -->
    <geom name="pedestal" class="arm_housing"
          type="cylinder" size="0.07 0.4325" pos="0 0 0.4325"/>
    <geom name="pedestal_foot" class="arm_housing"
          type="box" size="0.16 0.16 0.01" pos="0 0 0.01"/>

    <body name="link1" pos="0 0 0.95" childclass="robot">
      <inertial pos="0 0 0" mass="0.6" diaginertia="0.0008 0.0008 0.0008"/>
      <joint name="arm_j1" class="arm_proximal" type="hinge" axis="0 0 1" range="-2.9 2.9"/>
      <geom name="link1_motor" class="arm_housing" type="cylinder" size="0.055 0.035" pos="0 0 -0.05"/>

      <body name="link2">
        <inertial pos="0 0 0" mass="0.4" diaginertia="0.0005 0.0005 0.0005"/>
        <joint name="arm_j2" class="arm_proximal" type="hinge" axis="0 1 0" range="-1.75 1.75"/>
        <geom name="link2_motor" class="arm_housing" type="cylinder" size="0.05 0.045" zaxis="0 1 0"/>

        <body name="link3">
          <inertial pos="0.15 0 0" mass="1.0" diaginertia="0.0008 0.0079 0.0079"/>
          <joint name="arm_j3" class="arm_proximal" type="hinge" axis="1 0 0" range="-2.9 2.9"/>
          <geom name="upper_arm" type="capsule" size="0.032" fromto="0.07 0 0 0.25 0 0"/>

          <body name="link4" pos="0.30 0 0">
            <inertial pos="0.15 0 0" mass="0.6" diaginertia="0.0003 0.0047 0.0047"/>
            <joint name="arm_j4" class="arm_proximal" type="hinge" axis="0 1 0" range="-0.1 2.6"/>
            <geom name="elbow_motor" class="arm_housing" type="cylinder" size="0.045 0.04" zaxis="0 1 0"/>
            <geom name="forearm" type="capsule" size="0.026" fromto="0.055 0 0 0.255 0 0"/>

            <body name="link5" pos="0.30 0 0">
              <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
              <joint name="arm_j5" class="arm_wrist" type="hinge" axis="0 1 0" range="-1.9 1.9"/>
              <geom name="wrist_pitch" class="arm_housing" type="cylinder" size="0.03 0.03" zaxis="0 1 0"/>

              <body name="link6">
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
                <joint name="arm_j6" class="arm_wrist" type="hinge" axis="0 0 1" range="-1.5 1.5"/>
                <geom name="wrist_yaw" class="arm_housing" type="cylinder" size="0.026 0.02"/>

                <body name="link7">
                  <!-- wrist-roll actuator (XM540), palm and finger drives; fingers are child bodies -->
                  <inertial pos="0.0742745 0 0" mass="1.07716" diaginertia="0.0017 0.0010 0.0022"/>
                  <joint name="arm_j7" class="arm_roll" type="hinge" axis="1 0 0" range="-2.9 2.9"/>
                  <include file="gripper.xml"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- torque-driven: the joint PD / impedance law runs in the C++ backend -->
    <motor name="arm_m1" joint="arm_j1" gear="1" ctrllimited="true" ctrlrange="-36 36"/>
    <motor name="arm_m2" joint="arm_j2" gear="1" ctrllimited="true" ctrlrange="-36 36"/>
    <motor name="arm_m3" joint="arm_j3" gear="1" ctrllimited="true" ctrlrange="-24 24"/>
    <motor name="arm_m4" joint="arm_j4" gear="1" ctrllimited="true" ctrlrange="-24 24"/>
    <motor name="arm_m5" joint="arm_j5" gear="1" ctrllimited="true" ctrlrange="-8 8"/>
    <motor name="arm_m6" joint="arm_j6" gear="1" ctrllimited="true" ctrlrange="-8 8"/>
    <motor name="arm_m7" joint="arm_j7" gear="1" ctrllimited="true" ctrlrange="-8 8"/>
  </actuator>
</mujoco>
