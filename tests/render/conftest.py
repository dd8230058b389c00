"""The GL renderer the render tests draw with: one per test module, at gl_frames' size."""

import pytest

from .gl_frames import H, W


@pytest.fixture(scope="module")
def renderer(gl_window):
    from game.render.gl import GLRenderer

    renderer = GLRenderer(W, H)
    yield renderer
    renderer.close()  # its GL objects go with it (tests/render/test_gl_ownership.py)
