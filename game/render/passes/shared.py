"""What the passes share: a linked program with its uniforms, the loaded textures, the key
lights, the quad corners, and the GL state every frame starts from."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
from OpenGL import GL

from game.render.gpu import GpuObjects, load_image, upload_texture
from game.render.programs import program
from game.render.stadium import SHADOW_LIGHTS

# two triangles -1..1: a quad each glow and each capsule's shadow is stretched over
QUAD_CORNERS = np.array([(-1, -1), (1, -1), (1, 1), (-1, -1), (1, 1), (-1, 1)], np.float32)
SKY_CLEAR = (0.01, 0.015, 0.035)
DEFAULT_FLAG = "textures/flag_default.png"


class ShaderProgram:
    """A linked program and its uniform locations, looked up once; `gpu` holds the program."""

    def __init__(self, gpu: GpuObjects, vert: str, frag: str, name: str,
                 uniforms: tuple[str, ...]) -> None:
        self.id = gpu.program(program(vert, frag, name))
        self.u = {n: GL.glGetUniformLocation(self.id, n) for n in uniforms}
        self._held: dict[str, np.ndarray] = {}  # the matrix each uniform holds (see matrix)

    def matrix(self, name: str, m: np.ndarray) -> None:
        """Set a mat4 uniform (row-major `m`) of this program, which must be in use, unless it
        holds that very array already: a still camera's view-projection is one array from
        frame to frame (GLRenderer makes a new one when the camera moves, and no one writes
        into one), so most frames send none. Holding the array keeps it alive, so `is` cannot
        be fooled by a reused id."""
        if self._held.get(name) is m:
            return
        GL.glUniformMatrix4fv(self.u[name], 1, GL.GL_TRUE, m)
        self._held[name] = m


def light_dirs() -> tuple[np.ndarray, np.ndarray]:
    """The two key lights: from the stadium's centre towards each shadow-casting tower."""
    centre = np.array([0.0, 1.0, 5.0])
    dirs = []
    for lamp in SHADOW_LIGHTS:
        d = np.asarray(lamp) - centre
        dirs.append(d / np.linalg.norm(d))
    return dirs[0], dirs[1]


def light(programs: tuple[ShaderProgram, ...]) -> None:
    """Set the key lights (u_key0, u_key1) of lit programs, once."""
    key0, key1 = light_dirs()
    for p in programs:
        GL.glUseProgram(p.id)
        GL.glUniform3f(p.u["u_key0"], *key0)
        GL.glUniform3f(p.u["u_key1"], *key1)
    GL.glUseProgram(0)


class Textures:
    """Textures from data/ loaded with pygame's image loader, once each; None if unreadable."""

    def __init__(self, data_dir: Path) -> None:
        self.data_dir = data_dir
        self._loaded: dict[str, int | None] = {}

    def get(self, relative: str, repeat: bool = False) -> int | None:
        if relative in self._loaded:
            return self._loaded[relative]
        path = self.data_dir / relative
        tex = None
        try:
            tex = upload_texture(load_image(path), repeat=repeat)
        except Exception as exc:  # OSError, ValueError, pygame.error: any unreadable file
            logging.getLogger(__name__).warning("texture %s: %s; drawing it plain", path, exc)
        self._loaded[relative] = tex
        return tex

    def release(self) -> None:
        textures = [t for t in self._loaded.values() if t]
        if textures:
            GL.glDeleteTextures(textures)
        self._loaded.clear()


def frame_state(w: int, h: int, clear: int | None = None) -> None:
    """The state a frame (or the still camera's picture) starts drawing from, cleared."""
    GL.glViewport(0, 0, w, h)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glClearColor(*SKY_CLEAR, 1.0)
    GL.glClearStencil(0)
    GL.glDepthMask(GL.GL_TRUE)
    if clear is None:
        clear = GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT
    if clear:
        GL.glClear(clear)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LEQUAL)
    GL.glDisable(GL.GL_CULL_FACE)  # bodies and the ball turn it on for themselves
    GL.glDisable(GL.GL_BLEND)
