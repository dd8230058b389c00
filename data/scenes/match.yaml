# The match: everything a penalty kick needs. Each kick brings its own wind velocity.
format: 1
effects:
  net: true
  flags: 2
  wind:
    mode: steady
  ball: true
  keeper: true
  crowd: idle
sleeping: true
culling: true
