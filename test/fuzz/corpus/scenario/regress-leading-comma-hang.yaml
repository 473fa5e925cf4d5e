,eed: 1
model:
  timestep:: 1 0.001
seed: 2
