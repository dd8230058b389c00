# Titan: the biggest keeper there is, and he can be bigger still.
format: 1
name: Titan
description: Huge and slow. Grows to fill the goal for a few seconds.
colours:
  shirt: "#8e2b2b"
  shorts: "#1c1c1c"
  gloves: "#f1c40f"
  socks: "#8e2b2b"
  skin: "#8d5a3b"
look:
  hair: bald
  bulk: 1.55
body:
  height: 2.04
  reach: 0.95
stats:
  speed: 3.6
  dive: 4.6
  reaction: 0.26
power:
  name: Colossus
  description: Grows to 1.1 times his size for 3 seconds.
  effects:
    - type: grow
      scale: 1.1
      duration: 3.0
  limit:
    uses: 2
video: videos/titan.mp4
flag: textures/flag_titan.png
model: models/titan.glb
