# Big Gloves: a pair of oversized gloves on the pitch; whoever collects it catches better.
format: 1
name: Big Gloves
description: Sticky, oversized gloves for this kick.
colour: "#2ecc71"
chance: 0.2
effects:
  - type: sticky_gloves
    factor: 1.6
    duration: 6.0
