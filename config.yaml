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
#     physics at load 1.0, with the net's grid path); it fails the game's play checks: its middle
#     shot bulges the net under 0.5 m (depth and bulge errors: docs/ACCURACY.md, Presets)
#   medium: 4 substeps x 4 rounds, 6 x 4 flag cells (0.79-0.85 ms a frame in game.bench physics at
#     load 1.6-2.0; 4 x 8 0.84-0.85 ms back to back): on the front (4 x 8 no longer is) and it
#     passes every play check; the front's cheaper 4 x 1 and 4 x 2 bulge the net under 0.5 m and 8
#     x 2 runs twice the substeps every frame, calm or not (depth and bulge errors:
#     docs/ACCURACY.md, Presets)
#   high: substeps, not rounds (as Macklin et al. 2019 found): 40 x 2 and 24 x 16 flag cells, the
#     closest of the three to the references on the corner shot, the net in wind, the flag and the
#     spring; on the back-net shot the three are about alike (depth and bulge errors:
#     docs/ACCURACY.md, Presets); about 5x medium's time (game.bench physics at load 1.0: 4.50 ms
#     a frame with the net's grid path); it passes the play checks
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
