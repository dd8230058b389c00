"""Small helpers over raw GL 3.3 core objects: vertex arrays, buffers, textures, counted draws.

Every draw the renderer makes goes through `Counter` so `GLRenderer.stats` reports draw calls per
frame exactly (the benchmark's budget is 50).
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from OpenGL import GL
from OpenGL.raw.GL.VERSION.GL_1_0 import glTexImage2D as raw_tex_image_2d

FLOAT = 4


@dataclass
class Attribute:
    """One vertex attribute: location, component count, offset in floats within the stride."""

    location: int
    size: int
    offset: int


def vertex_array(data: np.ndarray | None, attributes: list[Attribute], *,
                 dynamic: bool = False, capacity_bytes: int = 0,
                 indices: np.ndarray | None = None) -> tuple[int, int, int | None]:
    """A VAO over one interleaved float32 VBO (and optionally an index buffer).

    Returns (vao, vbo, ebo). A dynamic buffer is allocated once at `capacity_bytes` (or the data's
    size) and later updated in place with glBufferSubData.
    """
    stride = sum(a.size for a in attributes) * FLOAT
    vao = GL.glGenVertexArrays(1)
    vbo = GL.glGenBuffers(1)
    GL.glBindVertexArray(vao)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo)
    usage = GL.GL_DYNAMIC_DRAW if dynamic else GL.GL_STATIC_DRAW
    if data is not None and not capacity_bytes:
        data = np.ascontiguousarray(data, dtype=np.float32)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, data.nbytes, data, usage)
    else:
        GL.glBufferData(GL.GL_ARRAY_BUFFER, capacity_bytes, None, usage)
        if data is not None:
            data = np.ascontiguousarray(data, dtype=np.float32)
            GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, data.nbytes, data)
    for a in attributes:
        GL.glEnableVertexAttribArray(a.location)
        GL.glVertexAttribPointer(a.location, a.size, GL.GL_FLOAT, GL.GL_FALSE, stride,
                                 ctypes.c_void_p(a.offset * FLOAT))
    ebo = None
    if indices is not None:
        ebo = GL.glGenBuffers(1)
        GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, ebo)
        idx = np.ascontiguousarray(indices, dtype=np.uint32)
        GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, GL.GL_STATIC_DRAW)
    GL.glBindVertexArray(0)
    return vao, vbo, ebo


def instance_buffer(vao: int, attributes: list[Attribute], capacity_bytes: int,
                    data: np.ndarray | None = None) -> int:
    """Attach a per-instance float32 buffer (divisor 1) to an existing VAO."""
    stride = sum(a.size for a in attributes) * FLOAT
    GL.glBindVertexArray(vao)
    vbo = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo)
    if data is not None:
        data = np.ascontiguousarray(data, dtype=np.float32)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, data.nbytes, data, GL.GL_STATIC_DRAW)
    else:
        GL.glBufferData(GL.GL_ARRAY_BUFFER, capacity_bytes, None, GL.GL_DYNAMIC_DRAW)
    for a in attributes:
        GL.glEnableVertexAttribArray(a.location)
        GL.glVertexAttribPointer(a.location, a.size, GL.GL_FLOAT, GL.GL_FALSE, stride,
                                 ctypes.c_void_p(a.offset * FLOAT))
        GL.glVertexAttribDivisor(a.location, 1)
    GL.glBindVertexArray(0)
    return vbo


def empty_texture(width: int, height: int, internal: int = GL.GL_RGBA8,
                  fmt: int = GL.GL_RGBA, kind: int = GL.GL_UNSIGNED_BYTE,
                  filtering: int = GL.GL_LINEAR) -> int:
    """A texture with storage but no pixels yet (a render target, an atlas filled piecewise),
    clamped at its edges: nothing is uploaded, so no pixels are made on the CPU for it."""
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    # the raw entry point: PyOpenGL's wrapper has no converter for UNSIGNED_INT_24_8
    raw_tex_image_2d(GL.GL_TEXTURE_2D, 0, internal, width, height, 0, fmt, kind, None)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, filtering)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, filtering)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
    return int(tex)


def upload_texture(pixels: np.ndarray, *, repeat: bool = False, mipmaps: bool = True) -> int:
    """An RGBA8 texture from an (h, w, 4) uint8 array whose first row is the image's top."""
    h, w = pixels.shape[:2]
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    # GL's first row is the bottom; flip so that v = 1 is the image's top.
    data = np.ascontiguousarray(pixels[::-1], dtype=np.uint8)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    data)
    wrap = GL.GL_REPEAT if repeat else GL.GL_CLAMP_TO_EDGE
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, wrap)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, wrap)
    if mipmaps:
        GL.glGenerateMipmap(GL.GL_TEXTURE_2D)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER,
                           GL.GL_LINEAR_MIPMAP_LINEAR)
    else:
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    return tex


def load_image(path: Path) -> np.ndarray:
    """An image file as (h, w, 4) uint8 RGBA, top row first, read with pygame's image loader."""
    import pygame

    surface = pygame.image.load(str(path))
    w, h = surface.get_size()
    raw = pygame.image.tobytes(surface, "RGBA")
    return np.frombuffer(raw, dtype=np.uint8).reshape(h, w, 4)


class Counter:
    """Counts the draw calls of one frame, by pass, so stats and tests can see them."""

    def __init__(self) -> None:
        self.calls = 0
        self.by_pass: dict[str, int] = {}
        self.instances: dict[str, int] = {}
        self.background_copies = 0

    def reset(self) -> None:
        self.calls = 0
        self.by_pass = {}
        self.instances = {}
        self.background_copies = 0

    def _count(self, name: str, instances: int = 1) -> None:
        self.calls += 1
        self.by_pass[name] = self.by_pass.get(name, 0) + 1
        self.instances[name] = self.instances.get(name, 0) + instances

    def arrays(self, name: str, mode: int, first: int, count: int) -> None:
        self._count(name)
        GL.glDrawArrays(mode, first, count)

    def elements(self, name: str, mode: int, count: int, offset: int = 0) -> None:
        self._count(name)
        GL.glDrawElements(mode, count, GL.GL_UNSIGNED_INT, ctypes.c_void_p(offset * 4))

    def elements_instanced(self, name: str, mode: int, count: int, instances: int) -> None:
        self._count(name, instances)
        GL.glDrawElementsInstanced(mode, count, GL.GL_UNSIGNED_INT, ctypes.c_void_p(0), instances)

    def arrays_instanced(self, name: str, mode: int, count: int, instances: int) -> None:
        self._count(name, instances)
        GL.glDrawArraysInstanced(mode, 0, count, instances)


class GpuObjects:
    """The GL names one owner made, deleted together by `release()`: whoever creates a buffer,
    vertex array, texture, framebuffer or program through (or into) this holds it until then."""

    def __init__(self) -> None:
        self.buffers: list[int] = []
        self.arrays: list[int] = []
        self.textures: list[int] = []
        self.framebuffers: list[int] = []
        self.programs: list[int] = []

    def vertex_array(self, *args, **kwargs) -> int:
        """`vertex_array(...)`, owning its VAO, VBO and index buffer; returns the VAO."""
        vao, vbo, ebo = vertex_array(*args, **kwargs)
        self.arrays.append(int(vao))
        self.buffers += [int(vbo)] + ([int(ebo)] if ebo is not None else [])
        return vao

    def buffer(self, name: int) -> int:
        self.buffers.append(int(name))
        return name

    def array(self, name: int) -> int:
        self.arrays.append(int(name))
        return name

    def texture(self, name: int) -> int:
        self.textures.append(int(name))
        return name

    def program(self, name: int) -> int:
        self.programs.append(int(name))
        return name

    def release(self) -> None:
        """Delete everything held (in the current context); the owner is empty afterwards."""
        if self.arrays:
            GL.glDeleteVertexArrays(len(self.arrays), self.arrays)
        if self.buffers:
            GL.glDeleteBuffers(len(self.buffers), self.buffers)
        if self.textures:
            GL.glDeleteTextures(self.textures)
        if self.framebuffers:
            GL.glDeleteFramebuffers(len(self.framebuffers), self.framebuffers)
        if self.programs:
            GL.glUseProgram(0)  # a program in use is only marked for deletion
        for name in self.programs:
            GL.glDeleteProgram(name)
        for names in (self.arrays, self.buffers, self.textures, self.framebuffers,
                      self.programs):
            names.clear()
