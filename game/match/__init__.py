"""Penalty shootout rules, the phases of one kick, and the CPU players.

Owns: who kicks next, the score and the kick record (`rules`), the life of one kick from aim to
settled ball (`kick`), CPU kickers and keepers (`cpu`), and the match session that ties them to a
physics world (`session`). May import game.physics and game.content; never pygame, never OpenGL:
everything here is driven by plain per-player actions, so tests and replays drive it the same way.
"""
