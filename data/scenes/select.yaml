# Character select: the two players' flags in a steady breeze.
format: 1
effects:
  flags: 2
  wind:
    mode: steady
    velocity: [3.0, 0.0, 1.0]
  crowd: idle
