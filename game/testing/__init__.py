"""Test and bench support, not the game: nothing the game runs imports this package.

- `samples`: hand-built Frames for every scene (the renderer's tests, `game.bench render`,
  tools/make_lineup.py), with the net, flags and keeper from one real game.physics kick.
- `standin`: a ballistic world with MatchWorld's contract and game.physics' own types (a cheap
  `world_factory` for the match and media tests and `game.bench video`).

May import anything in game (it plays and draws what the tests need), except OpenGL: the
renderer's tests bring their own context. tests/test_layering.py checks that only tests,
game.bench and tools import it.
"""
