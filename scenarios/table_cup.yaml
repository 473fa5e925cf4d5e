# One run at the grid study's nominal location: the cup on the table, the hand moved to a
# pre-grasp pose beside it, opened and closed. Every key and its unit: `reflexgrasp keys`.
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
  offset: [0.0, 0.0]
  mass: 0.12
  friction: 0.8
run:
  pregrasp: [0.43, 0.0, 0.76]
  duration: 4.0
  move_time: 1.5
