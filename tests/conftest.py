"""Test setup: SDL's dummy driver for logic tests, real Mesa GL (offscreen + EGL) for `gl` tests.

Both kinds run in one `python -m pytest`: logic tests first, then every `gl` test in one shared
offscreen GL context. PYOPENGL_PLATFORM is set to EGL here, before anything imports OpenGL.
"""

from __future__ import annotations

import ctypes.util
import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"
os.environ["PYOPENGL_PLATFORM"] = "egl"
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
os.environ.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))

GL_LIBRARIES = {
    "EGL": "libegl1 libegl-mesa0",
    "OpenGL": "libopengl0",
    "GL": "libgl1 libgl1-mesa-dri",
}
APT_HINT = ("apt-get install -y --no-install-recommends "
            "libgl1 libegl1 libegl-mesa0 libgl1-mesa-dri libopengl0")


def missing_gl_libraries() -> list[str]:
    """System libraries the gl tests need that this machine does not have."""
    missing = [f"lib{name} (Debian: {pkg})" for name, pkg in GL_LIBRARIES.items()
               if ctypes.util.find_library(name) is None]
    return missing


def pytest_collection_modifyitems(session, config, items):
    items.sort(key=lambda item: item.get_closest_marker("gl") is not None)  # gl tests last
    if any(item.get_closest_marker("gl") for item in items):
        missing = missing_gl_libraries()
        if missing:
            pytest.exit("the gl tests need Mesa's EGL/GL, missing here: " + ", ".join(missing)
                        + f"\ninstall them with: {APT_HINT}", returncode=4)


@pytest.fixture(scope="session")
def gl_window():
    """One offscreen 3.3 core GL context (640x360) shared by every gl test."""
    import pygame

    from game.render.window import open_window

    pygame.display.quit()
    os.environ["SDL_VIDEODRIVER"] = "offscreen"
    pygame.display.init()
    surface = open_window(640, 360, vsync=False, resizable=False)
    yield surface
    pygame.display.quit()
    os.environ["SDL_VIDEODRIVER"] = "dummy"
