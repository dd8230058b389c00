"""The offscreen GL route gives a real 3.3 core context, and the placeholder scene draws in it."""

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


def test_placeholder_draws_grass_below_and_sky_above(gl_window):
    from game.render.placeholder import CLEAR_COLOUR, PlaceholderScene
    from game.render.window import read_pixels

    w, h = gl_window.get_size()
    PlaceholderScene().draw(w, h)
    pixels = read_pixels(w, h).astype(int)
    sky = np.round(np.array(CLEAR_COLOUR) * 255).astype(int)
    assert np.abs(pixels[2, 2] - sky).max() <= 1
    grass = pixels[h - 5, w // 2]
    assert grass[1] > grass[0] + 40 and grass[1] > grass[2] + 40  # green dominates
