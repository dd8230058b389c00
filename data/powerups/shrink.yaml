# Shrink: the keeper shrinks for this kick (a gift for the kicker).
format: 1
name: Shrink Ray
description: The keeper shrinks to 80% for 4 seconds.
colour: "#e74c3c"
chance: 0.15
effects:
  - type: grow
    scale: 0.8
    duration: 4.0
