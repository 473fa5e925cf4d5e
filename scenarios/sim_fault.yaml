# A scenario that MuJoCo cannot integrate: the grid scenario in a scene with a spring far too
# stiff for the 1 ms step (models/scenes/table_unstable.xml). Every trial ends as a simulation
# fault (outcome sim_fault, the warning's name in trials.csv's fault column), the sweep still
# finishes, and summary.json counts them (controllers.<name>.sim_faults). A tiny grid: the point
# is the fault path, not the areas.
seed: 1
model:
  scene: models/scenes/table_unstable.xml
  timestep: 0.001
object:
  kind: cup
  mass: 0.12
  friction: 1.0
task:
  target_xy: [0.55, 0.0]
  place_xy: [0.45, -0.25]
grid:
  step: 0.025
  x_range: [-0.025, 0.025]
  y_range: [-0.025, 0.0]
