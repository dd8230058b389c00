"""The offscreen GL route gives a real 3.3 core context, and the game's renderer draws in it.

The sky is a full-screen pass, so inside the viewport nothing is ever left at the clear colour;
the one honest place the clear colour shows is outside a viewport smaller than the window (a
window just grown, before the renderer hears of it), which is what the screenshot check uses.
"""

import numpy as np
import pytest

pytestmark = pytest.mark.gl


def test_context_is_core_profile_3_3_or_newer(gl_window):
    from OpenGL import GL

    major = GL.glGetIntegerv(GL.GL_MAJOR_VERSION)
    minor = GL.glGetIntegerv(GL.GL_MINOR_VERSION)
    assert (int(major), int(minor)) >= (3, 3)
    mask = int(GL.glGetIntegerv(GL.GL_CONTEXT_PROFILE_MASK))
    assert mask & GL.GL_CONTEXT_CORE_PROFILE_BIT


def test_the_app_renderer_draws_a_stadium_and_leaves_the_clear_colour_outside_it(gl_window):
    from game.app import make_renderer
    from game.frame import Frame
    from game.render.gl import SKY_CLEAR, GLRenderer
    from game.render.window import read_pixels

    w, h = gl_window.get_size()
    renderer = make_renderer("offscreen", w // 2, h)  # the window is twice as wide
    assert isinstance(renderer, GLRenderer)
    renderer.draw(Frame(scene="loading"))  # no play, no HUD: the stadium alone
    pixels = read_pixels(w, h).astype(int)
    sky = np.round(np.array(SKY_CLEAR) * 255).astype(int)
    right = pixels[:, w // 2 + 2:].reshape(-1, 3)
    assert np.abs(right - sky).max() <= 1  # never drawn: only cleared
    left = pixels[:, : w // 2 - 2]
    assert left.std() > 20  # a picture, not a cleared screen
    grass = left[int(h * 0.9)].astype(int)  # the pitch under the default camera
    assert np.mean((grass[:, 1] > grass[:, 0] + 25) & (grass[:, 1] > grass[:, 2] + 25)) > 0.5
