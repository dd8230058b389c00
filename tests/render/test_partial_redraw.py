"""A still camera on a target that keeps its pixels puts back only what the last frame drew
over (game.render.regions), and the picture is the same, pixel for pixel, as when the whole
still picture is copied each frame."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from game.testing import samples

from .gl_frames import H, W, render

pytestmark = pytest.mark.gl


def moving_frames():
    """A kick as the renderer sees it: the ball flying into the net (which bulges), the keeper
    standing then diving, the kicker running up, the flags waving, the HUD's text changing."""
    base = samples.sample_frame("match", 0.0)
    rest, struck = samples.net_cloth(), samples.net_cloth(struck=True)
    stand, dive = samples.keeper_view("titan", x=0.2), samples.keeper_view("titan", state="dive")
    frames = []
    for i in range(12):
        u = i / 11
        ball = replace(base.ball, position=np.array([1.8 * u, 0.11 + 1.4 * u, 11.0 - 11.2 * u]))
        kicker = replace(base.kicker, run_up=0.55 + 0.05 * i, position=(-0.9 + 0.04 * i, 0.0,
                                                                       13.4 - 0.1 * i))
        hud = replace(base.hud, message="GREAT SAVE" if i in (5, 6) else "",
                      power=0.2 + 0.06 * i)
        frames.append(replace(base, time=i / 60, ball=ball, kicker=kicker, hud=hud,
                              keepers=[stand if i < 4 else dive],
                              cloths=[struck if i > 8 else rest,
                                      *samples.waving_flags(i / 10)]))
    return frames


@pytest.fixture(scope="module")
def full(gl_window):
    from game.render.gl import GLRenderer

    renderer = GLRenderer(W, H)
    yield renderer
    renderer.close()


def test_a_kick_drawn_by_parts_is_the_kick_drawn_whole(renderer, full, monkeypatch):
    monkeypatch.setattr(renderer, "kept_back_buffer", True)
    render(renderer, samples.sample_frame("menu", 0.0))  # another camera before the kick
    restored = []
    for frame in moving_frames():
        parts = render(renderer, frame)  # from what the buffer holds: the last frame, whole
        restored.append(renderer.restored)
        whole = render(full, frame)  # the old way: the still picture copied over everything
        assert full.restored is None
        assert np.array_equal(parts, whole)
    # the first frame is drawn live (a new camera), the second copies the new picture whole
    assert restored[:2] == [None, None]
    assert all(r is not None for r in restored[2:])
    share = [sum(w * h for _, _, w, h in r) / (W * H) for r in restored[2:]]
    assert max(share) < 0.7  # only part of the screen was put back


def test_a_moved_camera_or_a_live_frame_puts_back_everything(renderer, monkeypatch):
    monkeypatch.setattr(renderer, "kept_back_buffer", True)
    frame = samples.sample_frame("match", 0.0)
    render(renderer, frame)
    render(renderer, frame)
    assert renderer.restored is not None
    frame.camera = replace(frame.camera, eye=(0.4, 2.6, 19.0))
    render(renderer, frame)  # a new camera: drawn live, then a new picture
    assert renderer.restored is None
    render(renderer, frame)
    assert renderer.restored is None  # the picture is new: copied whole once
    render(renderer, frame)
    assert renderer.restored is not None
    monkeypatch.setattr(renderer, "kept_back_buffer", False)
    render(renderer, frame)
    assert renderer.restored is None


def test_a_gpu_driver_is_not_trusted_to_keep_its_back_buffer(gl_window, monkeypatch):
    from OpenGL import GL

    from game.render.window import back_buffer_kept

    monkeypatch.setattr(GL, "glGetString", lambda name: b"NVIDIA GeForce RTX 4090/PCIe/SSE2")
    assert back_buffer_kept() is False  # never tried: a GPU may exchange buffers at a swap


def test_a_part_that_is_not_finite_makes_the_next_frame_put_back_everything(renderer,
                                                                          monkeypatch):
    monkeypatch.setattr(renderer, "kept_back_buffer", True)
    frame = samples.sample_frame("match", 0.0)
    render(renderer, frame)
    render(renderer, frame)
    net = frame.cloths[0]
    broken = net.positions.copy()
    broken[5] = np.nan  # one node of the net lost: the rest is still drawn
    frame.cloths = [replace(net, positions=broken), *frame.cloths[1:]]
    render(renderer, frame)
    render(renderer, frame)
    assert renderer.restored == [(0, 0, W, H)]
