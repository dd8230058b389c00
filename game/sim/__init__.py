"""`python -m game.sim shot ...`: one kick simulated headless, reported as JSON for tools.

May import game.physics only (no pygame, no OpenGL).
"""
