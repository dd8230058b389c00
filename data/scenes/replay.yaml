# The replay re-simulates the kick bit for bit from behind the goal: net, ball and keeper
# must be as in match.yaml. The flags beside that camera are mostly out of view (culled).
format: 1
effects:
  net: true
  flags: 2
  wind:
    mode: steady
  ball: true
  keeper: true
  crowd: idle
