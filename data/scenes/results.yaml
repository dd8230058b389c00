# Results: the goal and its flags in calm air (they fall asleep), the crowd celebrating.
format: 1
effects:
  net: true
  flags: 2
  crowd: cheering
