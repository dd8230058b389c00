# Velcro: nothing bounces off these gloves.
format: 1
name: Velcro
description: Safe hands. Sticky gloves hold shots that would beat anyone else.
colours:
  shirt: "#7d3c98"
  shorts: "#17202a"
  gloves: "#58d68d"
  socks: "#17202a"
  skin: "#c68e68"
look:
  hair: short
  headgear: cap
  bulk: 1.8
body:
  height: 1.90
  reach: 0.86
stats:
  speed: 4.4
  dive: 5.2
  reaction: 0.22
power:
  name: Sticky Gloves
  description: Catches balls up to 4 times faster for 4 seconds.
  effects:
    - type: sticky_gloves
      factor: 4.0
      duration: 4.0
  limit:
    cooldown: 30.0
video: videos/velcro.mp4
flag: textures/flag_velcro.png
model: models/velcro.glb
