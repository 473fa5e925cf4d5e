<!-- coffee: bag of coffee grounds, box 90 x 60 x 150 mm (x y z), 0.34 kg, friction 0.9,
     softer contact (solref 0.02 1, wide solimp). Include inside a body with a freejoint;
     origin = object centre, bottom at z = -0.075. -->
<mujoco>
  <geom type="box" size="0.045 0.030 0.075" mass="0.34" friction="0.9 0.02 0.0001" condim="6" priority="1"
        solref="0.02 1" solimp="0.8 0.95 0.005" rgba="0.40 0.26 0.16 1"/>
</mujoco>
