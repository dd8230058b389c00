"""The renderer for SDL's dummy driver: draws nothing, counts frames, keeps the last Frame.

Same methods as `game.render.gl.GLRenderer`, so the app and states cannot tell which one they got;
tests read `frames` and `last` to see what would have been drawn. Imports no OpenGL.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from game.frame import Frame


@dataclass
class NullStats:
    """The fields of the GL renderer's stats, all zero: nothing is drawn."""

    draw_calls: int = 0
    cpu_ms: float = 0.0
    by_pass: dict[str, int] = field(default_factory=dict)
    instances: dict[str, int] = field(default_factory=dict)
    fps: float = 0.0
    frame_ms: float = 0.0


class NullRenderer:
    def __init__(self, width: int = 1280, height: int = 720):
        self.width, self.height = width, height
        self.frames = 0
        self.last: Frame | None = None
        self.scenes: dict[str, int] = {}
        self.stats = NullStats()

    def draw(self, frame: Frame) -> None:
        self.frames += 1
        self.last = frame
        self.scenes[frame.scene] = self.scenes.get(frame.scene, 0) + 1

    def resize(self, width: int, height: int) -> None:
        self.width, self.height = width, height
