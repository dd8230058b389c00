"""The stadium pass: the crowd (one instanced draw), the static stadium (one buffer, one draw),
the sky and the lamps' glows; for a camera that holds still, a picture of them drawn once and
each frame started from a copy of it."""

from __future__ import annotations

import numpy as np
from OpenGL import GL

from game.frame import Camera, Frame
from game.render import glsl
from game.render.gpu import (
    Attribute,
    Counter,
    GpuObjects,
    empty_texture,
    instance_buffer,
    vertex_array,
)
from game.render.meshes import CROWD_BLOCK, crowd_block_quads
from game.render.passes.shared import QUAD_CORNERS, ShaderProgram, frame_state, light
from game.render.stadium import build_stadium, crowd_centres

MAX_REGIONS = 1024  # rectangles put back a frame (more: the whole picture is copied)
CROWD_RADIUS = 3.2  # metres: a block of seats fits in a sphere this big round its centre
# the fans' shirts: home reds and whites, away blues and yellows, a few neutrals
CROWD_SHIRTS = ((0.85, 0.1, 0.12), (0.95, 0.95, 0.95), (0.7, 0.06, 0.08), (0.12, 0.3, 0.85),
                (0.95, 0.8, 0.1), (0.08, 0.15, 0.45), (0.15, 0.15, 0.15), (0.85, 0.1, 0.12))


def in_view(vp: np.ndarray, centres: np.ndarray, radius: float) -> np.ndarray:
    """Which spheres touch the view frustum (planes from the view-projection's rows)."""
    m = vp.astype(np.float64)
    planes = np.array([m[3] + m[0], m[3] - m[0], m[3] + m[1], m[3] - m[1], m[3] + m[2],
                       m[3] - m[2]])
    planes /= np.linalg.norm(planes[:, :3], axis=1, keepdims=True)
    dist = centres @ planes[:, :3].T + planes[:, 3]
    return np.all(dist > -radius, axis=1)


class StadiumPass:
    """Owns the stadium's buffers, the crowd's, the glows', their programs and the still
    camera's picture (an offscreen colour + depth/stencil target the size of the screen)."""

    def __init__(self, counter: Counter) -> None:
        self.counter = counter
        self.gpu = GpuObjects()
        keys = ("u_key0", "u_key1")
        self.p_static = ShaderProgram(self.gpu, glsl.STATIC_VERT, glsl.COLOUR_FRAG, "static",
                                      ("u_vp", *keys))
        self.p_crowd = ShaderProgram(self.gpu, glsl.CROWD_VERT, glsl.CROWD_FRAG, "crowd",
                                     ("u_vp", "u_time", "u_excite", "u_shirts"))
        self.p_glow = ShaderProgram(self.gpu, glsl.GLOW_VERT, glsl.GLOW_FRAG, "glow",
                                    ("u_view", "u_proj"))
        self.p_background = ShaderProgram(self.gpu, glsl.BACKGROUND_VERT, glsl.BACKGROUND_FRAG,
                                          "background", ("u_colour", "u_depth"))
        self.p_restore = ShaderProgram(self.gpu, glsl.BACKGROUND_RECTS_VERT,
                                       glsl.BACKGROUND_FRAG, "background_rects",
                                       ("u_colour", "u_depth"))
        self.p_sky = ShaderProgram(self.gpu, glsl.SKY_VERT, glsl.COLOUR_FRAG, "sky",
                                   ("u_inv_vp", "u_eye"))
        GL.glUseProgram(self.p_crowd.id)
        GL.glUniform3fv(self.p_crowd.u["u_shirts"], len(CROWD_SHIRTS),
                        np.array(CROWD_SHIRTS, dtype=np.float32))
        light((self.p_static,))
        stadium = build_stadium()
        # shared corners shaded once: llvmpipe runs the vertex shader on this thread
        unique, index = np.unique(stadium.static, axis=0, return_inverse=True)
        self.static_count = len(index)
        self.static_vao = self.gpu.vertex_array(
            unique, [Attribute(0, 3, 0), Attribute(1, 3, 3), Attribute(2, 3, 6),
                     Attribute(3, 1, 9)], indices=index.ravel())
        fans, fan_idx = crowd_block_quads()
        self.spectator_indices = len(fan_idx)
        self.crowd_size = len(stadium.crowd)
        self.crowd_vao = self.gpu.vertex_array(fans, [Attribute(0, 3, 0)], indices=fan_idx)
        self.crowd_blocks = stadium.crowd
        self.crowd_centres = crowd_centres(stadium.crowd)
        self.crowd_vbo = self.gpu.buffer(instance_buffer(
            self.crowd_vao, [Attribute(4, 3, 0), Attribute(5, 2, 3), Attribute(6, 1, 5)],
            stadium.crowd.nbytes))
        self._crowd_key: bytes | None = None
        self.crowd_visible = 0
        self.spectators = self.crowd_size * CROWD_BLOCK
        self.glow_count = len(stadium.glows)
        self.glow_vao = self.gpu.vertex_array(QUAD_CORNERS, [Attribute(0, 2, 0)])
        self.gpu.buffer(instance_buffer(self.glow_vao, [Attribute(1, 4, 0), Attribute(2, 3, 4)],
                                        0, stadium.glows))
        self.sky_vao = self.gpu.array(GL.glGenVertexArrays(1))  # no attributes: ids make it
        # the rectangles put back from the picture, two triangles each, remade each frame
        vao, vbo, _ = vertex_array(None, [Attribute(0, 2, 0)], dynamic=True,
                                   capacity_bytes=MAX_REGIONS * 6 * 2 * 4)  # no index buffer
        self.rects_vao, self.rects_vbo = self.gpu.array(vao), self.gpu.buffer(vbo)
        self._background_key: tuple | None = None
        self._background: tuple[int, int, int] | None = None
        self._background_buffers: list[int] = []

    def release(self) -> None:
        """Delete the still camera's picture, the buffers and the programs."""
        self._free_background()
        self.gpu.release()

    def _free_background(self) -> None:
        if self._background is not None:
            GL.glDeleteFramebuffers(1, [self._background[0]])
            GL.glDeleteTextures(self._background_buffers)
            self._background, self._background_buffers = None, []
        self._background_key = None

    def draw(self, target: int, cam: Camera, frame: Frame, key: tuple, cached: bool,
             view: np.ndarray, proj: np.ndarray, vp: np.ndarray, w: int, h: int,
             excite: float, restore: list[tuple[int, int, int, int]] | None = None) -> None:
        """Start the frame in `target`: from the still camera's picture when `cached` (drawn
        again only when `key`, the camera and screen, changed), else everything drawn live.

        `restore`: `target` still holds last frame's pixels, which were this picture except in
        these rectangles (x, y, w, h; game.render.regions): only they are copied back."""
        if cached:
            if self._background_key != key:
                self._draw_background(view, proj, vp, cam, frame, excite, w, h)
                self._background_key = key
                restore = None
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
            if restore is not None and len(restore) <= MAX_REGIONS:
                frame_state(w, h, clear=0)
                self._restore_background(w, h, restore)
            else:
                frame_state(w, h, clear=GL.GL_STENCIL_BUFFER_BIT)
                self._copy_background(target, w, h)
        else:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
            frame_state(w, h)
            self._scenery(view, proj, vp, cam, frame, excite)

    def _scenery(self, view: np.ndarray, proj: np.ndarray, vp: np.ndarray, cam: Camera,
                 frame: Frame, excite: float) -> None:
        """Everything that does not move with the play: crowd, stadium, sky, lamp glows."""
        # near to far, so the depth test throws away hidden pixels before they are shaded
        self._crowd(vp, frame, excite)
        self._static(vp)
        self._sky(cam, vp)
        self._glows(view, proj)

    def _draw_background(self, view: np.ndarray, proj: np.ndarray, vp: np.ndarray,
                         cam: Camera, frame: Frame, excite: float, w: int, h: int) -> None:
        if self._background is None or self._background[1:] != (w, h):
            self._make_background(w, h)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self._background[0])
        frame_state(w, h)
        self._scenery(view, proj, vp, cam, frame, excite)

    def _make_background(self, w: int, h: int) -> None:
        """An offscreen colour + depth/stencil target the size of the screen (made on resize).

        Both are textures, so the copy each frame is a draw that samples them (queued like any
        draw) rather than a blit, which llvmpipe performs by waiting for the frame in flight.
        """
        self._free_background()
        fbo = GL.glGenFramebuffers(1)
        colour = empty_texture(w, h, filtering=GL.GL_NEAREST)
        depth = empty_texture(w, h, GL.GL_DEPTH24_STENCIL8, GL.GL_DEPTH_STENCIL,
                              GL.GL_UNSIGNED_INT_24_8, GL.GL_NEAREST)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_TEXTURE_2D,
                                  colour, 0)
        GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT,
                                  GL.GL_TEXTURE_2D, depth, 0)
        self._background = (int(fbo), w, h)
        self._background_buffers = [int(colour), int(depth)]

    def _use_picture(self, prog) -> None:
        """`prog` in use with the still camera's picture bound: colours on unit 0, depths on 1."""
        GL.glUseProgram(prog.id)
        GL.glUniform1i(prog.u["u_colour"], 0)
        GL.glUniform1i(prog.u["u_depth"], 1)
        colour, depth = self._background_buffers
        GL.glActiveTexture(GL.GL_TEXTURE1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, depth)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glBindTexture(GL.GL_TEXTURE_2D, colour)

    def _copy_background(self, target: int, w: int, h: int) -> None:
        """Start the frame from the still camera's picture: its colours and its depths."""
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
        GL.glViewport(0, 0, w, h)
        GL.glDisable(GL.GL_BLEND)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_ALWAYS)  # depth writes need the test on; this one always passes
        GL.glDepthMask(GL.GL_TRUE)
        self._use_picture(self.p_background)
        GL.glBindVertexArray(self.sky_vao)
        self.counter.arrays("background", GL.GL_TRIANGLES, 0, 3)
        self.counter.background_copies += 1
        GL.glDepthFunc(GL.GL_LEQUAL)

    def _restore_background(self, w: int, h: int,
                            regions: list[tuple[int, int, int, int]]) -> None:
        """Copy the picture's colours and depths back in `regions` only, and zero the stencil
        there (the shadows' marks); everywhere else the buffer holds them already."""
        if not regions:
            return
        r = np.asarray(regions, dtype=np.float32).reshape(-1, 4)
        x0, y0 = r[:, 0] / w * 2 - 1, r[:, 1] / h * 2 - 1
        x1, y1 = (r[:, 0] + r[:, 2]) / w * 2 - 1, (r[:, 1] + r[:, 3]) / h * 2 - 1
        quads = np.ascontiguousarray(
            np.stack([x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1], axis=1), np.float32)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.rects_vbo)
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, quads.nbytes, quads)
        GL.glDepthFunc(GL.GL_ALWAYS)  # depth writes need the test on; this one always passes
        GL.glEnable(GL.GL_STENCIL_TEST)
        GL.glStencilMask(0xFF)
        GL.glStencilFunc(GL.GL_ALWAYS, 0, 0xFF)
        GL.glStencilOp(GL.GL_REPLACE, GL.GL_REPLACE, GL.GL_REPLACE)
        self._use_picture(self.p_restore)
        GL.glBindVertexArray(self.rects_vao)
        self.counter.arrays("background", GL.GL_TRIANGLES, 0, 6 * len(r))
        self.counter.background_copies += 1
        GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
        GL.glDisable(GL.GL_STENCIL_TEST)
        GL.glDepthFunc(GL.GL_LEQUAL)

    def _sky(self, cam: Camera, vp: np.ndarray) -> None:
        GL.glDepthMask(GL.GL_FALSE)
        GL.glUseProgram(self.p_sky.id)
        inv = np.linalg.inv(vp.astype(np.float64)).astype(np.float32)
        GL.glUniformMatrix4fv(self.p_sky.u["u_inv_vp"], 1, GL.GL_TRUE, inv)
        GL.glUniform3f(self.p_sky.u["u_eye"], *cam.eye)
        GL.glBindVertexArray(self.sky_vao)
        self.counter.arrays("sky", GL.GL_TRIANGLE_STRIP, 0, 16)
        GL.glDepthMask(GL.GL_TRUE)

    def _static(self, vp: np.ndarray) -> None:
        GL.glUseProgram(self.p_static.id)
        GL.glUniformMatrix4fv(self.p_static.u["u_vp"], 1, GL.GL_TRUE, vp)
        GL.glBindVertexArray(self.static_vao)
        self.counter.elements("stadium", GL.GL_TRIANGLES, self.static_count)

    def _crowd(self, vp: np.ndarray, frame: Frame, excite: float) -> None:
        GL.glUseProgram(self.p_crowd.id)
        GL.glUniformMatrix4fv(self.p_crowd.u["u_vp"], 1, GL.GL_TRUE, vp)
        GL.glUniform1f(self.p_crowd.u["u_time"], float(frame.time))
        GL.glUniform1f(self.p_crowd.u["u_excite"], excite)
        key = vp.tobytes()
        if key != self._crowd_key:  # the camera moved: send only the blocks it can see
            self._crowd_key = key
            seen = self.crowd_blocks[in_view(vp, self.crowd_centres, CROWD_RADIUS)]
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.crowd_vbo)
            GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, seen.nbytes, seen)
            self.crowd_visible = len(seen)
        if self.crowd_visible == 0:
            return
        GL.glBindVertexArray(self.crowd_vao)
        self.counter.elements_instanced("crowd", GL.GL_TRIANGLES, self.spectator_indices,
                                        self.crowd_visible)

    def _glows(self, view: np.ndarray, proj: np.ndarray) -> None:
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glUseProgram(self.p_glow.id)
        GL.glUniformMatrix4fv(self.p_glow.u["u_view"], 1, GL.GL_TRUE, view.astype(np.float32))
        GL.glUniformMatrix4fv(self.p_glow.u["u_proj"], 1, GL.GL_TRUE, proj.astype(np.float32))
        GL.glBindVertexArray(self.glow_vao)
        self.counter.arrays_instanced("glow", GL.GL_TRIANGLES, 6, self.glow_count)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glDisable(GL.GL_BLEND)
