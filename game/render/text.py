"""Text as GL textures: pygame renders a string once, the texture is kept until it is not used.

A HUD redraws the same strings every frame; re-rendering them with pygame and re-uploading them
each time would cost milliseconds. So textures are cached by (text, size, bold) and a string is
rendered again only when it changes. `created` counts uploads so tests can prove the cache works.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
import pygame
from OpenGL import GL

from game.render.gpu import upload_texture

MAX_CACHED = 256  # strings kept; the oldest unused texture is freed past this


@dataclass
class TextTexture:
    texture: int
    width: int
    height: int


class TextCache:
    """White text textures (tinted when drawn), keyed by string, size and weight."""

    def __init__(self) -> None:
        if not pygame.font.get_init():
            pygame.font.init()
        self._fonts: dict[tuple[int, bool], pygame.font.Font] = {}
        self._cache: OrderedDict[tuple[str, int, bool], TextTexture] = OrderedDict()
        self.created = 0
        self.evicted = 0  # textures deleted to make room: quads kept from before may name one

    def font(self, size: int, bold: bool = False) -> pygame.font.Font:
        key = (size, bold)
        if key not in self._fonts:
            name = pygame.font.match_font("dejavusans", bold=bold)
            font = pygame.font.Font(name, size) if name else pygame.font.Font(None, size)
            if bold and not name:
                font.set_bold(True)
            self._fonts[key] = font
        return self._fonts[key]

    def get(self, text: str, size: int, bold: bool = False) -> TextTexture:
        key = (text, size, bold)
        hit = self._cache.get(key)
        if hit is not None:
            self._cache.move_to_end(key)
            return hit
        surface = self.font(size, bold).render(text or " ", True, (255, 255, 255))
        w, h = surface.get_size()
        alpha = pygame.surfarray.array_alpha(surface).T  # (h, w)
        pixels = np.empty((h, w, 4), dtype=np.uint8)
        pixels[..., :3] = 255
        pixels[..., 3] = alpha
        entry = TextTexture(upload_texture(pixels, mipmaps=False), w, h)
        self.created += 1
        self._cache[key] = entry
        while len(self._cache) > MAX_CACHED:
            _, old = self._cache.popitem(last=False)
            GL.glDeleteTextures([old.texture])
            self.evicted += 1
        return entry

    def __len__(self) -> int:
        return len(self._cache)
