"""The game window and its OpenGL 3.3 core context (pygame + SDL)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import pygame

GL_VERSION = (3, 3)


def open_window(width: int, height: int, *, fullscreen: bool = False, vsync: bool = True,
                resizable: bool = True, title: str = "Shootout") -> pygame.Surface:
    """Open a window with an OpenGL 3.3 core-profile context and make it current."""
    pygame.display.init()
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MAJOR_VERSION, GL_VERSION[0])
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MINOR_VERSION, GL_VERSION[1])
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_PROFILE_MASK,
                                    pygame.GL_CONTEXT_PROFILE_CORE)
    pygame.display.gl_set_attribute(pygame.GL_DOUBLEBUFFER, 1)
    pygame.display.gl_set_attribute(pygame.GL_DEPTH_SIZE, 24)
    pygame.display.gl_set_attribute(pygame.GL_STENCIL_SIZE, 8)  # shadows never double up
    flags = pygame.OPENGL | pygame.DOUBLEBUF
    if fullscreen:
        flags |= pygame.FULLSCREEN
    elif resizable:
        flags |= pygame.RESIZABLE
    pygame.display.set_caption(title)
    surface = pygame.display.set_mode((width, height), flags, vsync=1 if vsync else 0)
    return surface


def toggle_fullscreen() -> tuple[int, int]:
    """F11: switch between window and fullscreen, keeping the GL context; returns the new size.

    Drivers that cannot (offscreen, dummy) leave the window as it is.
    """
    try:
        pygame.display.toggle_fullscreen()
    except pygame.error as exc:
        print(f"shootout: fullscreen toggle not available here: {exc}")
    return drawable_size()


def set_window_size(width: int, height: int) -> tuple[int, int]:
    """Resize the window in place (the settings screen's resolution), keeping the GL context:
    set_mode would make a new window and, on some platforms, a new context without our buffers.
    Returns the size the window has now."""
    try:
        from pygame._sdl2.video import Window

        Window.from_display_module().size = (int(width), int(height))
    except (ImportError, AttributeError, pygame.error) as exc:
        print(f"shootout: the window cannot be resized here ({exc}); restart to apply")
    return drawable_size()


def drawable_size() -> tuple[int, int]:
    """The size of the picture the window really shows, read back from GLX or EGL.

    SDL's own idea of the window size is what it asked for: with no window manager (Xvfb) a
    fullscreen request leaves the X window as it was while SDL reports the screen's size, and
    a frame drawn at that size is cropped. The GL drawable is the window the server has.
    Falls back on SDL's size where neither can be asked.
    """
    size = _glx_size() if os.environ.get("PYOPENGL_PLATFORM", "") != "egl" else _egl_size()
    return size or tuple(pygame.display.get_window_size())


def _glx_size() -> tuple[int, int] | None:
    try:
        import ctypes

        from OpenGL import GLX

        display, drawable = GLX.glXGetCurrentDisplay(), GLX.glXGetCurrentDrawable()
        if not display or not drawable:
            return None
        w, h = ctypes.c_uint(0), ctypes.c_uint(0)
        GLX.glXQueryDrawable(display, drawable, GLX.GLX_WIDTH, ctypes.byref(w))
        GLX.glXQueryDrawable(display, drawable, GLX.GLX_HEIGHT, ctypes.byref(h))
    except Exception:  # no GLX here (another platform, a driver without it)
        return None
    return (int(w.value), int(h.value)) if w.value and h.value else None


def _egl_size() -> tuple[int, int] | None:
    try:
        import ctypes

        from OpenGL import EGL

        display, surface = EGL.eglGetCurrentDisplay(), EGL.eglGetCurrentSurface(EGL.EGL_DRAW)
        if not display or not surface:
            return None
        w, h = ctypes.c_int(0), ctypes.c_int(0)
        EGL.eglQuerySurface(display, surface, EGL.EGL_WIDTH, ctypes.byref(w))
        EGL.eglQuerySurface(display, surface, EGL.EGL_HEIGHT, ctypes.byref(h))
    except Exception:  # no EGL here
        return None
    return (int(w.value), int(h.value)) if w.value > 0 and h.value > 0 else None


def read_pixels(width: int, height: int) -> np.ndarray:
    """The back buffer as an (height, width, 3) uint8 array, top row first."""
    from OpenGL import GL

    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glReadBuffer(GL.GL_BACK)
    data = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
    pixels = np.frombuffer(data, dtype=np.uint8).reshape(height, width, 3)
    return pixels[::-1].copy()


def save_png(pixels: np.ndarray, path: str | os.PathLike) -> Path:
    """Write an (h, w, 3) image as PNG atomically: a temporary file renamed into place."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    surface = pygame.image.frombuffer(np.ascontiguousarray(pixels).tobytes(),
                                      (pixels.shape[1], pixels.shape[0]), "RGB")
    fd, tmp = tempfile.mkstemp(prefix=path.stem + ".", suffix=".png", dir=path.parent)
    os.close(fd)
    try:
        pygame.image.save(surface, tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes it private; a picture is for everyone
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


SOFTWARE_RENDERERS = ("llvmpipe", "softpipe", "swrast")


def back_buffer_kept() -> bool:
    """Whether this window's back buffer keeps its pixels across a swap, so a frame may redraw
    only what changed (GLRenderer.kept_back_buffer). Tried, not assumed: two colours, each
    cleared, swapped and read back after its swap; and only on a software rasteriser (Mesa's
    under GLX copies the back buffer to the window at a swap), where redrawing the whole
    screen is what costs. A GPU driver is free to exchange buffers and is not asked.
    SHOOTOUT_FULL_REDRAW=1 says no without trying (every frame copies the whole picture)."""
    from OpenGL import GL

    if os.environ.get("SHOOTOUT_FULL_REDRAW"):
        return False
    renderer = (GL.glGetString(GL.GL_RENDERER) or b"").decode(errors="replace").lower()
    if not any(name in renderer for name in SOFTWARE_RENDERERS):
        return False
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glReadBuffer(GL.GL_BACK)
    kept = True
    for colour in ((0.2, 0.6, 0.4), (0.6, 0.2, 0.8)):
        GL.glClearColor(*colour, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        pygame.display.flip()
        got = np.frombuffer(GL.glReadPixels(0, 0, 1, 1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE),
                            dtype=np.uint8)
        kept = kept and bool(np.all(np.abs(got.astype(int) - np.round(np.array(colour) * 255))
                                    <= 1))
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    return kept


def wait_until_drawn() -> None:
    """Flush and wait until every command so far is drawn (what a swap waits for under GLX):
    lets a benchmark tell the rasteriser's time from the swap's own."""
    FrameFence._wait(_fence())


def _fence():
    from OpenGL import GL

    return GL.glFenceSync(GL.GL_SYNC_GPU_COMMANDS_COMPLETE, 0)


class FrameFence:
    """Lets at most `in_flight` presented frames wait for the driver, as a swap chain does.

    On the offscreen route a swap presents nothing, so nothing makes llvmpipe finish a frame
    before the next one starts; a benchmark counting swaps there counts frames that may never
    have been drawn (it read 290 fps where frames finished at about 85). After each swap, call
    `presented()`: it fences the frame and waits until the frame `in_flight` swaps ago is fully
    drawn, so the next frame's CPU work still overlaps the last one's rasterising.
    """

    def __init__(self, in_flight: int = 1) -> None:
        self.in_flight = max(0, int(in_flight))
        self._fences: list = []

    def presented(self) -> None:
        self._fences.append(_fence())
        while len(self._fences) > self.in_flight:
            self._wait(self._fences.pop(0))

    def drain(self) -> None:
        """Wait for every presented frame still in flight (before reading timings)."""
        while self._fences:
            self._wait(self._fences.pop(0))

    @staticmethod
    def _wait(fence) -> None:
        from OpenGL import GL

        GL.glClientWaitSync(fence, GL.GL_SYNC_FLUSH_COMMANDS_BIT, 10_000_000_000)  # 10 s
        GL.glDeleteSync(fence)
