controls:
  player1:
    shoot: escape
    special: p
  player2:
    up: f11
    down: i
