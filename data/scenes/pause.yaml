# Pause: a layer over the match; the match world stays frozen below it, nothing steps.
format: 1
effects: {}
