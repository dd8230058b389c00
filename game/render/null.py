"""The renderer for SDL's dummy driver: draws nothing, counts frames, keeps the last Frame.

Same methods as `game.render.gl.GLRenderer`, so the app and states cannot tell which one they got;
tests read `frames` and `last` to see what would have been drawn. Imports no OpenGL.

It still lays out each frame's text (game.render.ui, measured with pygame.font) so a headless
run counts the frames on which some string would not fit (`overflow_frames`, the summary's
`hud_overflow`), as the GL renderer does.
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
        self.overflow_frames = 0
        self.cut_texts: list = []  # the last cut frame's strings (game.render.ui.TextBox)
        self._canvas = None
        self._text_key: object = None
        self._text_cut = False

    def draw(self, frame: Frame) -> None:
        self.frames += 1
        self.last = frame
        self.scenes[frame.scene] = self.scenes.get(frame.scene, 0) + 1
        if self._cuts(frame):
            self.overflow_frames += 1

    def _cuts(self, frame: Frame) -> bool:
        """Whether this frame's text would be cut; laid out again only when the text changed."""
        from game.render import ui  # pygame.font: loaded on the first frame with text

        hud = None if frame.hud is None else ui.settled(frame.hud)
        key = (frame.scene, self.width, self.height, repr(hud), repr(frame.menu),
               repr(frame.overlay))
        if key != self._text_key:

            if self._canvas is None:
                self._canvas = ui.Canvas()
            self._canvas.width, self._canvas.height = self.width, self.height
            cut = ui.lay_out_text(self._canvas, frame)
            self._text_key, self._text_cut = key, bool(cut)
            if cut:
                self.cut_texts = cut
        return self._text_cut

    def resize(self, width: int, height: int) -> None:
        self.width, self.height = width, height
