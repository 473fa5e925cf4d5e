<!-- apple: sphere 80 mm diameter, 0.18 kg, friction 0.7. Include inside a body with a
     freejoint; origin = object centre, bottom at z = -0.040.
     A small box foot flush with the bottom stands in for the flattened base of a real apple
     (otherwise the sphere rolls away at the slightest touch); sphere raised 0.5 mm above it. -->
<mujoco>
  <geom type="sphere" size="0.0395" pos="0 0 0.0005" mass="0.175" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.55 0.80 0.20 1"/>
  <geom type="box" size="0.012 0.012 0.002" pos="0 0 -0.038" mass="0.005" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.55 0.80 0.20 1"/>
  <!-- stem, visual only -->
  <geom type="capsule" size="0.0025 0.006" pos="0 0 0.042" contype="0" conaffinity="0"
        mass="0" rgba="0.35 0.22 0.10 1"/>
</mujoco>
