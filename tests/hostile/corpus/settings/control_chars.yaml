controls:
  player1:
    up: "w\0"
    down: "\e[31mred"
    left: j
