# my keys
controls:
  player1:
    up: up
    down: x
    left: z
  player2:
    shoot: m
audio:
  master_volume: 0.3
