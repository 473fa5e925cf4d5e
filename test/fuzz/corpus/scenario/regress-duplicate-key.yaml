seed: 1
model:
  timestep: 0.001
seed: 2
