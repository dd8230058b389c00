"""One video's texture: allocated once at the video's size, refilled with glTexSubImage2D per frame.

Reallocating (glTexImage2D) every frame would make the driver find new storage each time; a
texture sized once and overwritten in place is the cheap path. Pictures come from
`game.media.VideoPlayer` as (height, width, 3) uint8 arrays, top row first, and are uploaded as
they are: texture row 0 is the picture's TOP row, so draw it with v = 0 at the top of the quad.
"""

from __future__ import annotations

import numpy as np
from OpenGL import GL


class VideoTexture:
    """An RGB8 texture for one video (or its title card); `show(player)` keeps it current."""

    def __init__(self, width: int, height: int) -> None:
        if width < 1 or height < 1:
            raise ValueError(f"video texture size must be positive, not {width}x{height}")
        self.width, self.height = width, height
        self.uploads = 0
        self.serial = -1  # the VideoView serial last uploaded
        self.texture = int(GL.glGenTextures(1))
        GL.glBindTexture(GL.GL_TEXTURE_2D, self.texture)
        for name, value in ((GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR),
                            (GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR),
                            (GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE),
                            (GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE)):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, name, value)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB8, width, height, 0, GL.GL_RGB,
                        GL.GL_UNSIGNED_BYTE, None)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)

    @classmethod
    def for_player(cls, player) -> VideoTexture:
        """A texture sized for a player's pictures, holding its current one."""
        texture = cls(*player.size)
        texture.upload(player.image)
        return texture

    def upload(self, image: np.ndarray) -> None:
        """Overwrite the whole texture with one (height, width, 3) uint8 picture."""
        if image.shape != (self.height, self.width, 3) or image.dtype != np.uint8:
            raise ValueError(f"video picture must be ({self.height}, {self.width}, 3) uint8 "
                             f"for this texture, not {image.shape} {image.dtype}")
        GL.glBindTexture(GL.GL_TEXTURE_2D, self.texture)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)  # RGB rows are not 4-byte aligned
        GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, self.width, self.height, GL.GL_RGB,
                           GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(image))
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
        self.uploads += 1

    def show(self, player, wait: float = 0.0) -> bool:
        """Advance the player to the frame due now and upload it if it changed."""
        changed = player.update(wait)
        if changed:
            self.upload(player.image)
        return changed

    def show_view(self, view) -> bool:
        """Upload a frame's VideoView picture if it is not the one already here."""
        if view.serial == self.serial:
            return False
        self.upload(view.image)
        self.serial = view.serial
        return True

    def read_back(self) -> np.ndarray:
        """The texture's pixels as (height, width, 3) uint8, row 0 first (for tests)."""
        GL.glBindTexture(GL.GL_TEXTURE_2D, self.texture)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
        if isinstance(data, np.ndarray):
            data = data.tobytes()
        return np.frombuffer(data, dtype=np.uint8).reshape(self.height, self.width, 3).copy()

    def delete(self) -> None:
        if self.texture:
            GL.glDeleteTextures([self.texture])
            self.texture = 0


def finish() -> None:
    """Wait for the GPU to complete queued work (benchmarks time uploads with it)."""
    GL.glFinish()


def renderer_name() -> str:
    """The GL renderer string, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits)'."""
    return GL.glGetString(GL.GL_RENDERER).decode()
