# reflexgrasp tune: full controller, bobyqa, 10 evaluations on the 25 mm grid of scenarios/grid_cup.yaml
# area 30625.00 mm2 (start 28750.00 mm2); every other key as given
seed: 1
model:
  scene: models/scenes/table.xml
  timestep: 0.001
sim:
  wire_codecs: false
rates:
  arm_pd_hz: 1000
  finger_pd_hz: 500
  sensor_hz: 200
  controller_hz: 300
sensors:
  tof_max_range: 0.20000000000000001
  tof_noise_std: 0
  tof_latency: 0
  force_noise_std: 0
  force_latency: 0
  contact_force_floor: 0.050000000000000003
faults:
  tof_dropout: 0
  tof_stuck_channel: -1
  tof_stuck_time: 0
  tof_spike_prob: 0
  tof_spike_size: 0.050000000000000003
  tof_extra_latency: 0
  force_bias: 0
  force_noise_std: 0
  dead_tip: none
scene:
  surface_z: 0.69999999999999996
  surface_friction: 0.40000000000000002
object:
  kind: cup
  offset: [0, 0]
  yaw: 0
  mass: 0.12
  friction: 0.80000000000000004
  scale: 1
variation:
  placement: 0
  yaw_deg: 0
arm:
  kp: [300, 300, 150, 150, 30, 30, 20]
  kd: [12, 12, 6, 6, 1, 1, 0.59999999999999998]
  gravity_compensation: true
  home_palm: [0.25, 0, 0.84999999999999998]
  home_yaw: 0
finger:
  kp_abd: 8
  kp_flex: 2.5
  kd: 0.050000000000000003
controller:
  kind: full
reflex:
  d_out_thresh: 0.089999999999999997
  d_fwd_thresh: 0.089999999999999997
  d_in_thresh: 0.089999999999999997
  d_in_des: 0.059999999999999998
  k_out: 20
  k_fwd: 30
  k_in: 5.8440000000000003
  d_near: 0.050000000000000003
  d_far: 0.107
  d_occlude: 0.040000000000000001
  theta_close_deg: 80
  gamma_a_deg: 20
  r_power: 0.029999999999999999
  gamma_v: 0.20000000000000001
  gamma_f: 0.5
  t_fail: 3
  field_kp_scale: 0.050000000000000003
  tip_damping: 1
grasp:
  squeeze_force: 7
  hold_stiffness: 200
  min_close_time: 0.25
  baseline_close_time: 0.80000000000000004
  max_regrasps: 3
  regrasp_move_time: 0.34999999999999998
  regrasp_clearance: 0.0080000000000000002
  pull_depth: 0.080000000000000002
  power_wrap_deg: 50
pose:
  baseline_object_width: 0.065000000000000002
  baseline_clearance: 0.01
  reflex_gap: 0.16
  tip_x: 0.12
task:
  target_xy: [0.55000000000000004, 0]
  place_xy: [0.45000000000000001, -0.25]
  approach_yaw: 0
  grasp_depth: 0.10349999999999999
  approach_distance: 0.20000000000000001
  approach_speed: 0.25
  speed: 0.5
  acceleration: 2
  lift_height: 0.10000000000000001
  transport_blend: 0
  release_time: 0.40000000000000002
  retract_distance: 0.080000000000000002
  set_down_tolerance: 0.050000000000000003
  upright_tolerance_deg: 20
  time_limit: 15
grid:
  step: 0.012500000000000001
  x_range: [-0.20000000000000001, 0.10000000000000001]
  y_range: [-0.10000000000000001, 0.10000000000000001]
  controllers: baseline,partial,full
clutter:
  count: 6
  refill_below: 3
  pool_per_kind: 3
  kinds: apple,coffee,cup,can,bowl
  region_x: [0.44, 0.62]
  region_y: [-0.16, 0.16]
  touch_probability: 0.69999999999999996
  attempts: 20
  episode_attempts: 10
  max_object_failures: 3
  max_empty_captures: 3
  miss_rate: 0
  false_positives: 0
  box_jitter_px: 2
  min_pixels: 150
  depth_trim: 0.10000000000000001
  centre_from_top: true
  depth_noise: true
  camera: d435i
  top_down: true
  top_down_classes: bowl
  top_down_depth: 0.02
  settle_time: 0.5
  min_gap: 0.0030000000000000001
  retry_radius: 0.029999999999999999
hw:
  drive_firmware: ""
  drive_i_max: [0, 0, 0, 0, 0, 0, 0]
  drive_kt: [0, 0, 0, 0, 0, 0, 0]
  drive_gr: [0, 0, 0, 0, 0, 0, 0]
  drive_kd_max: [5, 5, 5, 5, 5, 5, 5]
  board_firmware: eb563df
  board_wrist_bus: false
  board_state_hz: 199.1
