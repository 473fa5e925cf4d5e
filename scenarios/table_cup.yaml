# One grasp trial of the cup on the table at the nominal location, e.g.
#   reflexgrasp run --scenario scenarios/table_cup.yaml --set controller.kind=baseline
# Every key and its unit: `reflexgrasp keys`.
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
  friction: 1.0
