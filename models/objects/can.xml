<!-- can: 66 mm diameter x 122 mm tall, 0.35 kg (full drink can), friction 0.6. Include inside
     a body with a freejoint; origin = object centre, bottom at z = -0.061.
     Stands on a ring of 8 small spheres at its base rim, flush with the bottom (cylinder-box
     contacts are single-point in MuJoCo 2.2.2, see cup.xml); the collision cylinder starts 1 mm
     above the bottom. -->
<mujoco>
  <geom type="cylinder" size="0.033 0.0605" pos="0 0 0.0005" mass="0.34" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <geom type="sphere" size="0.002" pos="0.03100 0.00000 -0.059" mass="0.00125" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <geom type="sphere" size="0.002" pos="0.02192 0.02192 -0.059" mass="0.00125" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <geom type="sphere" size="0.002" pos="0.00000 0.03100 -0.059" mass="0.00125" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <geom type="sphere" size="0.002" pos="-0.02192 0.02192 -0.059" mass="0.00125" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <geom type="sphere" size="0.002" pos="-0.03100 0.00000 -0.059" mass="0.00125" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <geom type="sphere" size="0.002" pos="-0.02192 -0.02192 -0.059" mass="0.00125" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <geom type="sphere" size="0.002" pos="0.00000 -0.03100 -0.059" mass="0.00125" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <geom type="sphere" size="0.002" pos="0.02192 -0.02192 -0.059" mass="0.00125" friction="0.6 0.02 0.0001" condim="6" priority="1"
        rgba="0.75 0.77 0.82 1"/>
  <!-- label band, visual only -->
  <geom type="cylinder" size="0.0333 0.035" contype="0" conaffinity="0" mass="0" rgba="0.15 0.35 0.80 1"/>
</mujoco>
