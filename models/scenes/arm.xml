<!-- Forwarding stub, not a scene. MuJoCo 2.2.2 resolves nested <include>s relative to the ROOT
     file's directory, so when a root file in models/scenes/ includes ../platform.xml, the
     includes inside it ("arm.xml") are looked up here; this forwards to models/arm.xml. -->
<mujoco>
  <include file="../arm.xml"/>
</mujoco>
