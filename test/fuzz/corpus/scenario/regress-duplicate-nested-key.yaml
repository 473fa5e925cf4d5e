seed: 1
model:
  timestep: 0.001
  timestep: 0.002
