"""Text and small UI images in one GL texture, so a whole HUD is one draw.

A HUD redraws the same strings every frame; re-rendering them with pygame and re-uploading them
each time would cost milliseconds, so a string is rendered once, keyed by (text, size, bold),
and written into a shared atlas texture. llvmpipe pays about as much for each draw as for the
quads in it, and a draw ends wherever the texture changes: with every string, the white of the
panels and the kick dots' disc in one texture, a HUD's quads go in a single draw.

The atlas is filled shelf by shelf, and it is only ever started again between frames: a string
that does not fit while a frame is being laid out gets a texture of its own for now (`spilled`),
and the next frame's `new_frame` drops every string (the permanent images stay) and counts them
in `evicted`, so a layout kept from an earlier frame knows its texture coordinates are stale.
No texel a quad of the frame being drawn points at is ever written over. A string too large
for the atlas gets a texture of its own. `created` counts strings rendered, so tests can prove
the cache works.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pygame
from OpenGL import GL

from game.render.gpu import empty_texture, upload_texture
from game.render.ui import Metrics

ATLAS_SIZE = 2048  # texels a side (16 MiB of RGBA8); smaller only if GL cannot make one this big
REFILL_AT = 0.75  # share of the atlas's rows in use past which the next frame starts it again
PAD = 1  # transparent texels round each image, so linear filtering never reads a neighbour


@dataclass
class TextTexture:
    """Where a string's pixels are: a texture and the uv rectangle of its quad.

    uv is (u at the left, v at the top, u at the right, v at the bottom), as UiBatch.rect takes.
    """

    texture: int
    width: int
    height: int
    uv: tuple[float, float, float, float] = (0.0, 1.0, 1.0, 0.0)
    own: bool = False  # a texture of its own (too big for the atlas), deleted when dropped


class Atlas:
    """One RGBA8 texture filled with images on shelves; a band at the top is kept for ever."""

    def __init__(self, size: int = ATLAS_SIZE) -> None:
        limit = int(GL.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE))
        self.size = min(size, limit)
        # no pixels to start with: every image is written with its transparent border, and
        # nothing outside those borders is ever sampled
        self.texture = empty_texture(self.size, self.size)
        self.floor = 0  # rows below this hold the permanent images
        self._shelves: list[list[int]] = []  # [y, height, x of the first free column]
        self._top = 0  # first row no shelf uses
        self.writes = 0

    def _shelf_for(self, w: int, h: int) -> list[int] | None:
        for shelf in self._shelves:  # a shelf of about this height with room left
            if h <= shelf[1] <= h + h // 4 + 2 and shelf[2] + w <= self.size:
                return shelf
        if self._top + h > self.size:
            return None
        shelf = [self._top, h, 0]
        self._shelves.append(shelf)
        self._top += h
        return shelf

    def place(self, pixels: np.ndarray, permanent: bool = False) -> tuple[int, int] | None:
        """Write an (h, w, 4) image (top row first); its lower-left texel, or None if full.

        Permanent images must be placed before any other.
        """
        h, w = pixels.shape[0] + 2 * PAD, pixels.shape[1] + 2 * PAD
        if w > self.size:
            return None
        shelf = self._shelf_for(w, h)
        if shelf is None:
            return None
        x, y = shelf[2], shelf[0]
        shelf[2] += w
        block = np.zeros((h, w, 4), np.uint8)
        block[PAD:h - PAD, PAD:w - PAD] = pixels[::-1]  # GL rows run bottom to top
        GL.glBindTexture(GL.GL_TEXTURE_2D, self.texture)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, x, y, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                           np.ascontiguousarray(block))
        self.writes += 1
        if permanent:
            self.floor = self._top
            self._shelves = []
        return x + PAD, y + PAD

    def uv(self, x: int, y: int, w: int, h: int) -> tuple[float, float, float, float]:
        """The uv rectangle (left, top, right, bottom) of the image placed at texel (x, y)."""
        s = float(self.size)
        return (x / s, (y + h) / s, (x + w) / s, y / s)

    @property
    def used(self) -> float:
        """The share of the atlas's rows that shelves have taken."""
        return self._top / self.size

    def clear(self) -> None:
        """Forget every image above the permanent band (their texels are overwritten later)."""
        self._shelves = []
        self._top = self.floor


class TextCache(Metrics):
    """White text (tinted when drawn), keyed by string, size and weight, in an Atlas."""

    def __init__(self, atlas: Atlas) -> None:
        super().__init__()
        self.atlas = atlas
        self._cache: dict[tuple[str, int, bool], TextTexture] = {}
        self.created = 0
        self.evicted = 0  # strings dropped to make room: quads kept from before may name one
        self.spilled = 0  # strings given their own texture this frame: the atlas was full

    def new_frame(self) -> None:
        """Between frames: start the atlas again if it is nearly full or a string spilled."""
        if self.spilled or self.atlas.used > REFILL_AT:
            self._drop_all()
        self.spilled = 0

    def get(self, text: str, size: int, bold: bool = False) -> TextTexture:
        key = (text, size, bold)
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        surface = self.font(size, bold).render(text or " ", True, (255, 255, 255))
        w, h = surface.get_size()
        alpha = pygame.surfarray.array_alpha(surface).T  # (h, w)
        pixels = np.empty((h, w, 4), dtype=np.uint8)
        pixels[..., :3] = 255
        pixels[..., 3] = alpha
        at = self.atlas.place(pixels)
        if at is None:  # full (or larger than the atlas): never evict mid-frame, spill
            self.spilled += w <= self.atlas.size
            entry = TextTexture(upload_texture(pixels, mipmaps=False), w, h, own=True)
        else:
            entry = TextTexture(self.atlas.texture, w, h, self.atlas.uv(*at, w, h))
        self.created += 1
        self._cache[key] = entry
        return entry

    def _drop_all(self) -> None:
        own = [e.texture for e in self._cache.values() if e.own]
        if own:
            GL.glDeleteTextures(own)
        self.evicted += len(self._cache)
        self._cache.clear()
        self.atlas.clear()

    def release(self) -> None:
        """Delete the textures of strings too large for the atlas (the atlas is its owner's)."""
        own = [e.texture for e in self._cache.values() if e.own]
        if own:
            GL.glDeleteTextures(own)
        self._cache.clear()

    def __len__(self) -> int:
        return len(self._cache)
