"""The GL side of screen-space drawing: game.render.ui's quads into one buffer, one draw per
run of quads that share a texture.

`UiBatch` is a `ui.Canvas` whose labels name real textures (game.render.text's atlas), so every
layout in game.render.ui draws through it unchanged; `flush` uploads a layer's quads with one
glBufferSubData into a buffer made once. Text, the white of solid panels and the dots' disc
share one atlas, so a whole HUD is one draw call; only pictures with textures of their own
(flags, a video) start another.
"""

from __future__ import annotations

import numpy as np
from OpenGL import GL

from game.render import glsl
from game.render.gpu import Attribute, Counter, upload_texture, vertex_array
from game.render.programs import program
from game.render.text import Atlas, TextCache
from game.render.ui import SHADOW, Canvas, disc_pixels

MAX_QUADS = 2048
QUAD_FLOATS = 6 * 8


class UiBatch(Canvas):
    """Collects quads for one layer of the screen and draws them in submission order."""

    def __init__(self, counter: Counter) -> None:
        self.atlas = Atlas()
        self.cache = TextCache(self.atlas)  # also Canvas's `text`
        super().__init__(self.cache)
        self.counter = counter
        self.program = program(glsl.UI_VERT, glsl.UI_FRAG, "ui")
        self.u_screen = GL.glGetUniformLocation(self.program, "u_screen")
        self.vao, self.vbo, _ = vertex_array(
            None, [Attribute(0, 2, 0), Attribute(1, 2, 2), Attribute(2, 4, 4)], dynamic=True,
            capacity_bytes=MAX_QUADS * QUAD_FLOATS * 4)
        # a 1x1 white texture for 3D passes that draw untextured (the ball with no image)
        self.white = upload_texture(np.full((1, 1, 4), 255, dtype=np.uint8), mipmaps=False)
        x, y = self.atlas.place(np.full((4, 4, 4), 255, dtype=np.uint8), permanent=True)
        u, v = (x + 2) / self.atlas.size, (y + 2) / self.atlas.size  # inside, so all white
        self.white_uv = (u, v, u, v)
        disc = disc_pixels()
        self.disc_uv = self.atlas.uv(*self.atlas.place(disc, permanent=True), *disc.shape[1::-1])
        self.solid_texture = self.atlas.texture
        self._uploaded: list[tuple] = []  # what the buffer holds now
        self._uploaded_rects = np.zeros((0, 4), np.float32)  # their x0, y0, x1, y1
        # this frame's quads' rectangles (pixels, y down), one array a flush: what the 2D
        # layers drew over (game.render.regions)
        self.painted: list[np.ndarray] = []

    def release(self) -> None:
        """Delete this batch's program, vertex array and buffer, its white texture, the atlas
        and the strings that had textures of their own."""
        self.cache.release()
        GL.glDeleteVertexArrays(1, [self.vao])
        GL.glDeleteBuffers(1, [self.vbo])
        GL.glDeleteTextures([self.white, self.atlas.texture])
        GL.glUseProgram(0)  # a program in use is only marked for deletion
        GL.glDeleteProgram(self.program)

    def begin(self, width: int, height: int) -> None:
        """A new frame: the only moment the atlas may start again (see TextCache.new_frame),
        so no string drawn this frame, or still in a quad kept from the last, is overwritten."""
        self.text.new_frame()
        self.painted = []
        super().begin(width, height)

    def _text_quad(self, text: str, px: int, bold: bool, x0: float, y0: float, x1: float,
                   y1: float, colour, shadow_offset: float | None) -> None:
        t = self.text.get(text, px, bold)
        if shadow_offset is not None:
            o = shadow_offset
            self.rect(x0 + o, y0 + o, x1 + o, y1 + o, SHADOW, t.texture, t.uv)
        self.rect(x0, y0, x1, y1, colour, t.texture, t.uv)

    # -- drawing -------------------------------------------------------------------------
    def flush(self) -> None:
        """Upload this layer's quads in one call and draw one run per texture change."""
        quads = self._quads[:MAX_QUADS]
        self._quads = []
        if not quads:
            return
        if quads != self._uploaded:  # a HUD that did not change is not rebuilt or re-sent
            self._upload(quads)
        self.painted.append(self._uploaded_rects)
        GL.glUseProgram(self.program)
        GL.glUniform2f(self.u_screen, float(self.width), float(self.height))
        GL.glBindVertexArray(self.vao)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        textures = [row[12] for row in quads]
        start = 0
        for i in range(1, len(textures) + 1):
            if i == len(textures) or textures[i] != textures[start]:
                GL.glBindTexture(GL.GL_TEXTURE_2D, textures[start])
                self.counter.arrays("ui", GL.GL_TRIANGLES, start * 6, (i - start) * 6)
                start = i
        GL.glBindVertexArray(0)

    def _upload(self, quads: list[tuple]) -> None:
        self._uploaded = quads
        q = np.array([row[:12] for row in quads], dtype=np.float32)
        self._uploaded_rects = np.c_[np.minimum(q[:, 0], q[:, 2]), np.minimum(q[:, 1], q[:, 3]),
                                     np.maximum(q[:, 0], q[:, 2]), np.maximum(q[:, 1], q[:, 3])]
        x0, y0, x1, y1, u0, v0, u1, v1 = (q[:, i] for i in range(8))
        colour = q[:, 8:12]
        corners = [(x0, y0, u0, v0), (x1, y0, u1, v0), (x1, y1, u1, v1),
                   (x0, y0, u0, v0), (x1, y1, u1, v1), (x0, y1, u0, v1)]
        data = np.empty((len(q), 6, 8), dtype=np.float32)
        for i, (cx, cy, cu, cv) in enumerate(corners):
            data[:, i, 0], data[:, i, 1], data[:, i, 2], data[:, i, 3] = cx, cy, cu, cv
            data[:, i, 4:8] = colour
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.vbo)
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, data.nbytes, data)
