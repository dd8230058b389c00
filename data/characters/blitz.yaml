# Blitz: small and quick, and quicker still when it counts.
format: 1
name: Blitz
description: Light on her feet. A burst of speed covers the whole goal.
colours:
  shirt: "#f39c12"
  shorts: "#2c3e50"
  gloves: "#ecf0f1"
  socks: "#f39c12"
  hair: "#1a1a1a"
look:
  hair: mohawk
  bulk: 1.0
body:
  height: 1.72
  reach: 0.72
stats:
  speed: 6.4
  dive: 6.8
  reaction: 0.14
power:
  name: Afterburner
  description: Moves and dives 1.8 times as fast for 2.5 seconds.
  effects:
    - type: speed_burst
      factor: 1.8
      duration: 2.5
  limit:
    cooldown: 25.0
video: videos/blitz.mp4
flag: textures/flag_blitz.png
model: models/blitz.glb
