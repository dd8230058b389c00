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
#   low: 4 substeps x 1 round, 6 x 4 flag cells: the cheapest (0.91 ms a frame in game.bench
#     physics at load 1.0, with the net's grid path) and the least accurate: the 30 m/s ball stops
#     shortest of the reference's depth and the net bulges least (depth and bulge errors:
#     docs/ACCURACY.md, Presets); it fails the game's play checks
#   medium: 4 substeps x 8 rounds, 6 x 4 flag cells (1.12 ms a frame in game.bench physics at load
#     1.0 with the net's grid path, 0.96 ms at load 0.7; the frame's Python cut since takes 0.90x
#     of that, back to back at load 1.4-1.9: docs/PHYSICS.md): the coarser flags pay for the
#     rounds; the front's cheaper 4 x 2, and 3, 4, 6 or 16 rounds, fail one of the game's play
#     checks (docs/ACCURACY.md), stopping the rounds at 0.25% over-stretch the 0.5 m bulge (depth
#     and bulge errors: docs/ACCURACY.md, Presets)
#   high: substeps, not rounds (as Macklin et al. 2019 found): 40 x 2 is the closest of the three
#     to the reference in depth and bulge (depth and bulge errors: docs/ACCURACY.md, Presets),
#     about 4x medium's time (game.bench physics at load 1.0: 4.50 ms a frame with the net's grid
#     path, 5.77 ms before it at load 0.5); its middle shot's ball rolls back to the line (the
#     play checks: where a ball ends is not converged, docs/PHYSICS.md, Presets)
physics:
  preset: medium               # Physics quality preset; one of low, medium, high

game:
  replays: true                # Show a slow-motion replay after each kick; true or false
  idle_timeouts: false         # Take an idle player's kick for him (8 s to aim, 3 s on the meter; the last 3 s are counted down); true or false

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
