<!-- cup: 65 mm diameter x 110 mm tall, 0.12 kg, friction 0.8. Include inside a body with a
     freejoint; origin = object centre, bottom at z = -0.055. Geoms are unnamed on purpose
     (several copies may share a scene).
     MuJoCo 2.2.2 collides cylinder-box with a single MPR contact, so a cylinder standing on a
     box table rocks and spins. The cup therefore stands on a ring of 8 small spheres at its base
     rim (r = 30.5 mm, flush with the bottom: 8 sphere-box contacts), so it rests on its full
     base and a push at mid-height slides it before it tips, as a real cup does (a foot inscribed
     in the base tipped it whenever mu > 0.4); the collision cylinder starts 1 mm above the
     bottom. priority="1": the object's friction is its friction against the hand; the support
     surfaces (priority 2, scene.surface_friction) set theirs against every object. -->
<mujoco>
  <geom type="cylinder" size="0.0325 0.0545" pos="0 0 0.0005" mass="0.11" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="sphere" size="0.002" pos="0.03050 0.00000 -0.053" mass="0.00125" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="sphere" size="0.002" pos="0.02157 0.02157 -0.053" mass="0.00125" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="sphere" size="0.002" pos="0.00000 0.03050 -0.053" mass="0.00125" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="sphere" size="0.002" pos="-0.02157 0.02157 -0.053" mass="0.00125" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="sphere" size="0.002" pos="-0.03050 0.00000 -0.053" mass="0.00125" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="sphere" size="0.002" pos="-0.02157 -0.02157 -0.053" mass="0.00125" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="sphere" size="0.002" pos="0.00000 -0.03050 -0.053" mass="0.00125" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <geom type="sphere" size="0.002" pos="0.02157 -0.02157 -0.053" mass="0.00125" friction="1.0 0.02 0.0001" condim="6" priority="1"
        rgba="0.85 0.25 0.20 1"/>
  <!-- rim band, visual only -->
  <geom type="cylinder" size="0.0330 0.004" pos="0 0 0.051" contype="0" conaffinity="0"
        mass="0" rgba="0.95 0.95 0.92 1"/>
</mujoco>
