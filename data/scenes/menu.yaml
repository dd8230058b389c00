# Title menu: one corner flag flying in a gusting breeze behind the title.
format: 1
effects:
  flags: 1
  wind:
    mode: gusting
    velocity: [4.0, 0.0, 1.5]
    gust: 0.5
  crowd: idle
