"""One module per screen: loading, menu, select, match, replay, results, pause, settings.

A state updates in fixed steps from per-player Controls and the step's system presses, and
describes itself as a `game.frame.Frame`; the app keeps them on a stack (pause is a layer over the
match). A state uses the app only through `host.StateHost` (tests/test_state_host.py checks it).
May import match, physics, content, input, audio, frame and settings; never OpenGL.
"""
