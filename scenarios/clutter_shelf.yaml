# Autonomous clutter clearing (Sec. V-B, Table II): the vision planner takes one RGB-D image,
# picks the closest detection and hands its target to the full reflex controller, which puts the
# object in the bin; a cleared shelf is set up again, as the paper's person did. The scene is the paper's:
# one object of each kind of Fig. 5b on the shelf, apart from each other (denser clutter:
# --set clutter.count=6 --set clutter.pool_per_kind=3 --set clutter.touch_probability=0.7
# --set clutter.min_gap=0.003), the grasps starting ~35 cm from the objects.
#   reflexgrasp clutter --scenario scenarios/clutter_shelf.yaml --attempts 117 --jobs 2 --out out/clutter
# Every key and its unit: `reflexgrasp keys`.
seed: 1
model:
  scene: models/scenes/shelf.xml
  timestep: 0.001
rates:
  arm_pd_hz: 1000
  finger_pd_hz: 500
  sensor_hz: 200
  controller_hz: 300
sensors:
  tof_max_range: 0.2
scene:
  surface_z: 0.70
arm:
  home_palm: [0.10, -0.35, 0.92]   # waits by the bin, out of the camera's view,
  home_yaw: -1.3                   # the hand turned away from the shelf
controller:
  kind: full
task:
  time_limit: 15
  # peak palm speed off the approach: at 0.5 m/s the place took 3.6 s (the paper: 2.6 s); above
  # 0.75 the joints' speed limits bind (README, "Time per grasp")
  speed: 0.75
  # the carry passes its via points (lifted, above the bin) without stopping: 0.25 took the place
  # from 3.1 to 2.7 s at the same success; 0.5 (2.2 s) let 6 objects pivot out of the pinch
  # under the lift's and the carry's accelerations at once (README, "Time per grasp")
  transport_blend: 0.25
clutter:
  count: 5
  # the shelf is cleared, then set up again: every kind is tried about as often, as in Table II
  # (16-26 attempts each). Topping it up below 3 left the bowl at the back untried while the
  # closest-first planner took each refilled front object: can 36, bowl 12 (docs/clutter.md)
  refill_below: 1
  pool_per_kind: 2
  kinds: apple,coffee,cup,can,bowl
  region_x: [0.44, 0.62]
  region_y: [-0.25, 0.25]
  touch_probability: 0.0
  min_gap: 0.04
  attempts: 117
  episode_attempts: 10
  miss_rate: 0.05
  false_positives: 0.05
  box_jitter_px: 2.0
  depth_trim: 0.10
  depth_noise: true
  top_down: false          # the from-above grasp of the bowl (README: it does worse here)
