<!-- Table scene with the cup at the nominal grasp location (0.55, 0, 0.755): for viewing.
     mujoco-simulate models/scenes/table_cup.xml   (then load key "home" in the Simulation panel)
     This is a leaf file: do not include it elsewhere (its keyframe fixes nq = 22). -->
<mujoco model="table_cup">
  <include file="table.xml"/>
  <worldbody>
    <body name="cup" pos="0.55 0 0.755">
      <freejoint name="cup_free"/>
      <include file="../objects/cup.xml"/>
    </body>
  </worldbody>
  <keyframe>
    <!-- home: gripper horizontal, palm at (0.45, 0, 0.85), fingers straight; cup at rest -->
    <key name="home"
         qpos="0 -0.6368 0 1.8257 -1.1889 0 0   0 0 0 0   0 0 0 0   0.55 0 0.755 1 0 0 0"/>
  </keyframe>
</mujoco>
