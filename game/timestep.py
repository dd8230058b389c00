"""The game's one fixed step: FRAME_DT seconds per step of physics, match, states and replays.

Its own module (a leaf: it imports nothing) so that the app loop and the screens can read it
without importing game.physics, which loads numba before the loading screen is up.
"""

FRAME_DT = 1.0 / 60.0  # s: one game frame; physics substeps inside it
