# Gale: reads the wind and calls it up when the kicker strikes.
format: 1
name: Gale
description: Wiry and sharp. Calls a gust that blows the shot wide.
colours:
  shirt: "#48c9b0"
  shorts: "#0e6251"
  gloves: "#f7dc6f"
  socks: "#0e6251"
  hair: "#c9a227"
look:
  hair: long
  headgear: headband
  bulk: 1.45
body:
  height: 1.80
  reach: 0.78
stats:
  speed: 5.0
  dive: 5.8
  reaction: 0.18
power:
  name: Crosswind
  description: A 20 m/s gust across the goal for 1.5 seconds, the way Gale holds.
  effects:
    - type: gust
      wind: [20.0, 0.0, 0.0]
      towards: held
      gust: 0.3
      duration: 1.5
  limit:
    uses: 1
    cooldown: 10.0
video: videos/gale.mp4
flag: textures/flag_gale.png
model: models/gale.glb
