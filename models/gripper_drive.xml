<!--
  Gripper cables, motors and sensors (fragment; included by platform.xml at the top level).
  One <fixed> tendon per XM430 motor; tendon length = motor shaft angle [rad] = R q with
  (rows = motors abd, mcp, pip, dip; cols = joints abd, mcp, pip, dip)
      R = [1 0   0   0
           0 1   0   0
           0 0.5 1   0
           0 0.5 0.5 1]
  (joint pulleys r = 6 mm = motor pulley; 3 mm idlers on each proximal joint). A motor torque
  tau_m on the tendon gives joint torques tau_joint = R^T tau_m.
  ctrlrange +-4.1 N m = XM430-W350 stall torque at 12 V.
-->
<mujoco>
  <tendon>
    <fixed name="l_cable_abd"><joint joint="l_abd" coef="1"/></fixed>
    <fixed name="l_cable_mcp"><joint joint="l_mcp" coef="1"/></fixed>
    <fixed name="l_cable_pip"><joint joint="l_mcp" coef="0.5"/><joint joint="l_pip" coef="1"/></fixed>
    <fixed name="l_cable_dip"><joint joint="l_mcp" coef="0.5"/><joint joint="l_pip" coef="0.5"/><joint joint="l_dip" coef="1"/></fixed>
    <fixed name="r_cable_abd"><joint joint="r_abd" coef="1"/></fixed>
    <fixed name="r_cable_mcp"><joint joint="r_mcp" coef="1"/></fixed>
    <fixed name="r_cable_pip"><joint joint="r_mcp" coef="0.5"/><joint joint="r_pip" coef="1"/></fixed>
    <fixed name="r_cable_dip"><joint joint="r_mcp" coef="0.5"/><joint joint="r_pip" coef="0.5"/><joint joint="r_dip" coef="1"/></fixed>
  </tendon>

  <actuator>
    <motor name="l_motor_abd" tendon="l_cable_abd" gear="1" ctrllimited="true" ctrlrange="-4.1 4.1"/>
    <motor name="l_motor_mcp" tendon="l_cable_mcp" gear="1" ctrllimited="true" ctrlrange="-4.1 4.1"/>
    <motor name="l_motor_pip" tendon="l_cable_pip" gear="1" ctrllimited="true" ctrlrange="-4.1 4.1"/>
    <motor name="l_motor_dip" tendon="l_cable_dip" gear="1" ctrllimited="true" ctrlrange="-4.1 4.1"/>
    <motor name="r_motor_abd" tendon="r_cable_abd" gear="1" ctrllimited="true" ctrlrange="-4.1 4.1"/>
    <motor name="r_motor_mcp" tendon="r_cable_mcp" gear="1" ctrllimited="true" ctrlrange="-4.1 4.1"/>
    <motor name="r_motor_pip" tendon="r_cable_pip" gear="1" ctrllimited="true" ctrlrange="-4.1 4.1"/>
    <motor name="r_motor_dip" tendon="r_cable_dip" gear="1" ctrllimited="true" ctrlrange="-4.1 4.1"/>
  </actuator>

  <sensor>
    <!-- ToF rays: origin at the site, direction = site +z; a miss reads -1 (map to max range).
         Fingertip rays start at the sphere centre (own body excluded), so a reading is the
         distance from the tip centre, i.e. 10 mm more than from the sphere surface.
         cutoff is documentation only in MuJoCo 2.2.2 (a miss still reads -1). -->
    <rangefinder name="tof_l_out" site="tof_l_out" cutoff="0.2"/>
    <rangefinder name="tof_l_fwd" site="tof_l_fwd" cutoff="0.2"/>
    <rangefinder name="tof_l_in"  site="tof_l_in"  cutoff="0.2"/>
    <rangefinder name="tof_palm"  site="tof_palm"  cutoff="0.2"/>
    <rangefinder name="tof_r_in"  site="tof_r_in"  cutoff="0.2"/>
    <rangefinder name="tof_r_fwd" site="tof_r_fwd" cutoff="0.2"/>
    <rangefinder name="tof_r_out" site="tof_r_out" cutoff="0.2"/>
  </sensor>
</mujoco>
