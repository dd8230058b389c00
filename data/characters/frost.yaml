# Frost: a cool head who makes the ball hang in the air.
format: 1
name: Frost
description: Calm and steady. Freezes the ball in mid-flight for a moment.
colours:
  shirt: "#5dade2"
  shorts: "#ffffff"
  gloves: "#1b4f72"
  socks: "#ffffff"
  skin: "#f1d4c0"
look:
  hair: short
  headgear: beanie
  bulk: 1.0
body:
  height: 1.86
  reach: 0.82
stats:
  speed: 4.6
  dive: 5.4
  reaction: 0.20
power:
  name: Cold Snap
  description: The ball moves at 60% speed for half a second.
  effects:
    - type: slow_ball
      factor: 0.6
      duration: 0.5
  limit:
    uses: 2
video: videos/frost.mp4
flag: textures/flag_frost.png
model: models/frost.glb
