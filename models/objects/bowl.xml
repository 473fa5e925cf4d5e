<!-- bowl: 150 mm rim diameter (100 mm base), 60 mm tall, 0.25 kg, friction 0.7. Hollow:
     bottom disc + 16 thin wall boxes flaring from r = 50 mm at the base to r = 75 mm at the
     rim (wall 6 mm thick), so fingers meet the rim/wall. Include inside a body with a
     freejoint; origin = object centre, bottom at z = -0.030 (the COM sits lower; MuJoCo
     computes it from the geoms). It stands on a ring of 8 small spheres at its base rim (r = 48
     mm; cylinder-box is single-point in MuJoCo 2.2.2, see cup.xml); disc and walls are raised
     1 mm / 2.4 mm so they do not touch the table as well. -->
<mujoco>
  <geom type="cylinder" size="0.050 0.004" pos="0 0 -0.025" mass="0.06" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="sphere" size="0.002" pos="0.04800 0.00000 -0.028" mass="0.00125" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="sphere" size="0.002" pos="0.03394 0.03394 -0.028" mass="0.00125" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="sphere" size="0.002" pos="0.00000 0.04800 -0.028" mass="0.00125" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="sphere" size="0.002" pos="-0.03394 0.03394 -0.028" mass="0.00125" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="sphere" size="0.002" pos="-0.04800 0.00000 -0.028" mass="0.00125" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="sphere" size="0.002" pos="-0.03394 -0.03394 -0.028" mass="0.00125" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="sphere" size="0.002" pos="0.00000 -0.04800 -0.028" mass="0.00125" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="sphere" size="0.002" pos="0.03394 -0.03394 -0.028" mass="0.00125" friction="0.7 0.02 0.0001" condim="6" priority="1"
        rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.06250 0.00000 0.00240" xyaxes="0.92308 0.00000 -0.38462 0.00000 1.00000 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.05774 0.02392 0.00240" xyaxes="0.85281 0.35325 -0.38462 -0.38268 0.92388 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.04419 0.04419 0.00240" xyaxes="0.65271 0.65271 -0.38462 -0.70711 0.70711 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.02392 0.05774 0.00240" xyaxes="0.35325 0.85281 -0.38462 -0.92388 0.38268 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.00000 0.06250 0.00240" xyaxes="0.00000 0.92308 -0.38462 -1.00000 0.00000 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="-0.02392 0.05774 0.00240" xyaxes="-0.35325 0.85281 -0.38462 -0.92388 -0.38268 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="-0.04419 0.04419 0.00240" xyaxes="-0.65271 0.65271 -0.38462 -0.70711 -0.70711 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="-0.05774 0.02392 0.00240" xyaxes="-0.85281 0.35325 -0.38462 -0.38268 -0.92388 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="-0.06250 0.00000 0.00240" xyaxes="-0.92308 0.00000 -0.38462 0.00000 -1.00000 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="-0.05774 -0.02392 0.00240" xyaxes="-0.85281 -0.35325 -0.38462 0.38268 -0.92388 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="-0.04419 -0.04419 0.00240" xyaxes="-0.65271 -0.65271 -0.38462 0.70711 -0.70711 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="-0.02392 -0.05774 0.00240" xyaxes="-0.35325 -0.85281 -0.38462 0.92388 -0.38268 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.00000 -0.06250 0.00240" xyaxes="0.00000 -0.92308 -0.38462 1.00000 0.00000 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.02392 -0.05774 0.00240" xyaxes="0.35325 -0.85281 -0.38462 0.92388 0.38268 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.04419 -0.04419 0.00240" xyaxes="0.65271 -0.65271 -0.38462 0.70711 0.70711 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
  <geom type="box" size="0.003 0.0135 0.0325" pos="0.05774 -0.02392 0.00240" xyaxes="0.85281 -0.35325 -0.38462 0.38268 0.92388 0.00000" mass="0.01125"
        friction="0.7 0.02 0.0001" condim="6" priority="1" rgba="0.95 0.85 0.45 1"/>
</mujoco>
