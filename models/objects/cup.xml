<!-- cup: 65 mm diameter x 110 mm tall, 0.12 kg, friction 0.8. Include inside a body with a
     freejoint; origin = object centre, bottom at z = -0.055. Geoms are unnamed on purpose
     (several copies may share a scene).
     MuJoCo 2.2.2 collides cylinder-box with a single MPR contact, so a cylinder standing on a
     box table rocks and spins. The cup therefore stands on a thin square box "foot" (inscribed
     in the base, flush with the bottom: box-box gives 4 contacts); the collision cylinder
     starts 1 mm above the bottom. -->
<mujoco>
  <geom type="cylinder" size="0.0325 0.0545" pos="0 0 0.0005" mass="0.11" friction="0.8 0.005 0.0001"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="box" size="0.022 0.022 0.002" pos="0 0 -0.053" mass="0.01" friction="0.8 0.005 0.0001"
        rgba="0.85 0.25 0.20 1"/>
  <!-- rim band, visual only -->
  <geom type="cylinder" size="0.0330 0.004" pos="0 0 0.051" contype="0" conaffinity="0"
        mass="0" rgba="0.95 0.95 0.92 1"/>
</mujoco>
