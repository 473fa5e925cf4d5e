# The grid success-area study of Sec. V-A / Fig. 6: the cup displaced on a 12.5 mm grid around
# the nominal grasp location; every trial commands that nominal location. Table I's parameters are
# the defaults (`reflexgrasp keys` lists every key, its unit and range; override with --set).
seed: 1
model:
  scene: models/scenes/table.xml
  timestep: 0.001
rates:
  arm_pd_hz: 1000
  finger_pd_hz: 500
  sensor_hz: 200
  controller_hz: 300
sensors:
  tof_max_range: 0.2
  tof_noise_std: 0.0
  tof_latency: 0.0
scene:
  surface_z: 0.70
object:
  kind: cup
  mass: 0.12
  friction: 0.8
task:
  target_xy: [0.55, 0.0]
  place_xy: [0.45, -0.25]
grid:
  step: 0.0125
  x_range: [-0.20, 0.10]   # wider towards the robot: beta_near makes those offsets alike
  y_range: [-0.10, 0.10]
  controllers: baseline,partial,full
