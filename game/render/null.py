"""The renderer for SDL's dummy driver: draws nothing, counts frames, keeps the last Frame.

Same methods as `game.render.gl.GLRenderer`, so the app and states cannot tell which one they got;
tests read `frames` and `last` to see what would have been drawn. Imports no OpenGL.
"""

from __future__ import annotations

from game.frame import Frame
from game.render.stats import RenderStats  # all zero here: nothing is drawn


class NullRenderer:
    def __init__(self, width: int = 1280, height: int = 720):
        self.width, self.height = width, height
        self.frames = 0
        self.last: Frame | None = None
        self.scenes: dict[str, int] = {}
        self.stats = RenderStats()

    def draw(self, frame: Frame) -> None:
        self.frames += 1
        self.last = frame
        self.scenes[frame.scene] = self.scenes.get(frame.scene, 0) + 1

    def resize(self, width: int, height: int) -> None:
        self.width, self.height = width, height
