# Shootout defaults. Every key is declared in game/settings.py (type, range, help);
# a wrong value is reported at start and that setting falls back to its default.
# Regenerate after changing a declaration: python -m game.settings > config.yaml

window:
  width: 1280                  # Window width in pixels; an integer from 320 to 7680
  height: 720                  # Window height in pixels; an integer from 240 to 4320
  fullscreen: false            # Start in fullscreen (F11 toggles); true or false
  vsync: true                  # Wait for the display's refresh; true or false
  frame_cap: 60                # Most frames per second drawn (0: no cap); an integer from 0 to 1000

audio:
  master_volume: 0.8           # Master volume; a number from 0.0 to 1.0
  effects_volume: 1.0          # Kick, post, net, whistle; a number from 0.0 to 1.0
  crowd_volume: 0.6            # Crowd ambience; a number from 0.0 to 1.0

# Physics presets (docs/ACCURACY.md: what accuracy costs in time):
#   low: the cheapest point on the front that never let a ball through (0.8-0.95 ms); the net may
#     stretch up to ~0.1 past the 10% limit in wind
#   medium: the knee of the front (1.0-1.3 ms): strain within ~0.06 of the limit; the next point
#     down the front (8 iterations) costs 2x for half the depth error
#   high: substeps first, as Macklin et al. 2019 found (they cut the wind and strain errors most
#     per ms), 4 iterations for the ball in the net: ~4.2-4.8 ms, 4x less depth error on a 30 m/s
#     shot, strain within 0.01
physics:
  preset: medium               # Physics quality preset; one of low, medium, high

# Key names as pygame spells them ('w', 'left shift', 'up', '[').
# One key may not serve two actions, across both players.
controls:
  player1:
    up: w                      # player1 up
    down: s                    # player1 down
    left: a                    # player1 left
    right: d                   # player1 right
    shoot: left shift          # player1 shoot
    spin_left: q               # player1 spin left
    spin_right: e              # player1 spin right
    special: left ctrl         # player1 special
  player2:
    up: up                     # player2 up
    down: down                 # player2 down
    left: left                 # player2 left
    right: right               # player2 right
    shoot: right shift         # player2 shoot
    spin_left: '['             # player2 spin left
    spin_right: ']'            # player2 spin right
    special: right ctrl        # player2 special
