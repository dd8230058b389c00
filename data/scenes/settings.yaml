# settings: nothing is simulated here.
format: 1
effects: {}
