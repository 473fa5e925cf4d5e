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
  tof_noise_std: 0.003   # the public hand model's rangefinders (hand.xml noise="0.003"), seeded per cell
  tof_latency: 0.0
scene:
  surface_z: 0.70
object:
  kind: cup
  mass: 0.12
  friction: 1.0
task:
  target_xy: [0.55, 0.0]
  place_xy: [0.45, -0.25]
  # the trial starts at rest at the pre-grasp, the hand open, as if the arm had come in from
  # behind along the approach line; the palm is then 0.35 m from the cup, the paper's distance
  # from the start of the grasping trajectory to the objects (Sec. V-B)
  start_at_pregrasp: true
  approach_distance: 0.25
grid:
  step: 0.0125
  # every set closed by failures or by cells inside the hand at the start (a test checks it)
  x_range: [-0.225, 0.10]
  y_range: [-0.10, 0.10]
  controllers: baseline,partial,full
