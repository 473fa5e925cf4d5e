object:
  ? [kind, mass]
  : 1
