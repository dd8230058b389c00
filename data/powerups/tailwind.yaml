# Tailwind: a gust toward the goal and a quicker keeper at once (effects compose).
format: 1
name: Storm Front
description: Wind toward the goal and a quicker keeper for 2 seconds.
colour: "#95a5a6"
chance: 0.1
effects:
  - type: gust
    wind: [0.0, 0.0, -8.0]
    duration: 2.0
  - type: speed_burst
    factor: 1.3
    duration: 2.0
