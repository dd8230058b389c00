"""Drawing a Frame with the real renderer and reading its pixels back, for the gl tests."""

import numpy as np

W, H = 640, 360


def render(renderer, frame) -> np.ndarray:
    """(H, W, 3) ints of `frame` as `renderer` drew it."""
    from game.render.window import read_pixels

    renderer.draw(frame)
    return read_pixels(W, H).astype(int)
