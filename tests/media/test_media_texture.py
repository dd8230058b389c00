"""The video texture holds the decoded frame's pixels (real GL: Mesa, offscreen EGL)."""

from __future__ import annotations

import numpy as np
import pytest
from media_helpers import frame_number, write_clip

from game.media import VideoPlayer, title_card

pytestmark = pytest.mark.gl


def test_the_texture_holds_the_frame_due_now(gl_window, tmp_path, clock):
    from game.render.video_texture import VideoTexture

    clip = write_clip(tmp_path / "clip.mp4", frames=30)
    with VideoPlayer(clip, title="Titan", clock=clock) as player:
        texture = VideoTexture.for_player(player)
        try:
            texture_id = texture.texture
            for n in (0, 7, 19):
                clock.now = n / 30
                assert texture.show(player, wait=5.0)
                pixels = texture.read_back()
                assert np.array_equal(pixels, player.image)  # exactly what was decoded
                assert frame_number(pixels) == n
            assert texture.texture == texture_id  # one texture, refilled in place
            assert texture.uploads == 4  # the first (black) picture + three frames
        finally:
            texture.delete()


def test_show_view_uploads_only_a_new_picture(gl_window, tmp_path, clock):
    from game.render.video_texture import VideoTexture

    with VideoPlayer(tmp_path / "missing.mp4", title="Frost", clock=clock, size=(96, 54),
                     report=lambda m: None) as player:
        texture = VideoTexture(96, 54)
        try:
            assert texture.show_view(player.view())
            assert not texture.show_view(player.view())  # same picture: no upload
            assert texture.uploads == 1
            assert np.array_equal(texture.read_back(), title_card("Frost", (96, 54)))
        finally:
            texture.delete()


def test_a_picture_of_another_size_is_refused(gl_window):
    from game.render.video_texture import VideoTexture

    texture = VideoTexture(32, 16)
    try:
        with pytest.raises(ValueError, match=r"\(16, 32, 3\)"):
            texture.upload(np.zeros((16, 31, 3), np.uint8))
    finally:
        texture.delete()
