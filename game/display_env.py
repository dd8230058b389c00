"""Choose SDL's video driver and PyOpenGL's platform together, before OpenGL is imported.

PyOpenGL binds its platform (GLX, EGL) at the first `import OpenGL`, and it must match the kind of
context SDL creates; a mismatch lets `glGetString` work and then fails later with "Attempt to
retrieve context when no valid context". So `main.py` calls `choose()` first of all.

Routes:
- "window":    a real window. X11 -> GLX (PYOPENGL_PLATFORM unset); Wayland -> EGL.
- "offscreen": no display needed (screenshots, benchmarks, GL tests): SDL offscreen + EGL.
- "dummy":     no GL at all (headless logic runs and tests): SDL dummy driver.
"""

from __future__ import annotations

import os
import sys

ROUTES = ("window", "offscreen", "dummy")


def has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def choose(route: str) -> str:
    """Set SDL_VIDEODRIVER and PYOPENGL_PLATFORM for `route`; returns the video driver chosen."""
    if route not in ROUTES:
        raise ValueError(f"route must be one of {ROUTES}, not {route!r}")
    if route != "dummy" and "OpenGL" in sys.modules:
        raise RuntimeError("OpenGL was imported before the GL platform was chosen")
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    if route == "dummy":
        os.environ["SDL_VIDEODRIVER"] = "dummy"
        return "dummy"
    if route == "offscreen":
        os.environ["SDL_VIDEODRIVER"] = "offscreen"
        os.environ["PYOPENGL_PLATFORM"] = "egl"
        return "offscreen"
    driver = os.environ.get("SDL_VIDEODRIVER", "")
    if not driver:
        driver = "wayland" if os.environ.get("WAYLAND_DISPLAY") and not os.environ.get(
            "DISPLAY") else "x11"
        if sys.platform in ("win32", "darwin"):
            driver = ""  # SDL's own default; PyOpenGL picks WGL / CGL by itself
    if driver:
        os.environ["SDL_VIDEODRIVER"] = driver
    if driver in ("wayland", "offscreen", "kmsdrm"):
        os.environ["PYOPENGL_PLATFORM"] = "egl"
    elif driver == "x11":
        os.environ.pop("PYOPENGL_PLATFORM", None)  # GLX, PyOpenGL's default on Linux
    return driver


def quiet_audio_if_headless(route: str) -> None:
    """Headless runs have no sound card: SDL's dummy audio keeps the mixer from failing loudly."""
    if route != "window":
        os.environ.setdefault("SDL_AUDIODRIVER", "dummy")


def import_pygame():
    """Import pygame without the 0.2-0.4 s its resource helper spends importing pkg_resources.

    pygame.pkgdata tries `pkg_resources` first and falls back on plain file paths when the
    import fails, which is all this game needs (pygame's bundled font is a file beside it). The
    block lasts only for pygame's own import: anything imported later sees pkg_resources.
    """
    if "pygame" in sys.modules:
        return sys.modules["pygame"]
    blocked = "pkg_resources" not in sys.modules
    if blocked:
        sys.modules["pkg_resources"] = None  # makes `import pkg_resources` raise ImportError
    try:
        import pygame
    finally:
        if blocked and sys.modules.get("pkg_resources", False) is None:
            del sys.modules["pkg_resources"]
    return pygame
