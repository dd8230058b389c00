"""Playback timing: frame N shows at N/fps, late frames are dropped, loops continue, threads end."""

from __future__ import annotations

import threading

import numpy as np
import pytest
from media_helpers import frame_number, numbered_picture, write_clip

from game.media import VideoPlayer

FPS = 30
WAIT = 5.0  # real seconds update() may wait for the decoder thread; it returns as soon as it can


def test_frame_n_is_shown_at_n_over_fps(numbered_clip, clock):
    with VideoPlayer(numbered_clip, title="Titan", clock=clock) as player:
        assert player.fps == pytest.approx(FPS)
        shown = []
        for n in range(30):
            clock.now = n / FPS
            assert player.update(wait=WAIT)
            shown.append((player.index, frame_number(player.image)))
        assert shown == [(n, n) for n in range(30)]
        assert player.dropped == 0


def test_a_frame_stays_until_the_next_is_due(numbered_clip, clock):
    with VideoPlayer(numbered_clip, title="Titan", clock=clock) as player:
        clock.now = 3 / FPS
        player.update(wait=WAIT)
        clock.now = 3.9 / FPS  # still frame 3's slot
        assert not player.update(wait=0.2)
        assert player.index == 3
        assert frame_number(player.image) == 3


def test_a_slow_game_drops_frames_instead_of_lagging(numbered_clip, clock):
    with VideoPlayer(numbered_clip, title="Titan", clock=clock) as player:
        player.update(wait=WAIT)
        assert player.index == 0
        clock.now = 20 / FPS  # the game stalled for 2/3 s
        assert player.update(wait=WAIT)
        assert player.index == 20
        assert frame_number(player.image) == 20
        assert player.dropped == 19
        clock.now = 21 / FPS
        player.update(wait=WAIT)
        assert (player.index, player.dropped) == (21, 19)


def test_play_once_finishes_after_the_last_frame_has_had_its_time(numbered_clip, clock):
    with VideoPlayer(numbered_clip, title="Titan", clock=clock) as player:
        clock.now = 29 / FPS
        player.update(wait=WAIT)
        assert player.index == 29
        player.update(wait=0.2)
        assert not player.finished  # frame 29 is on screen until t = 30/30
        clock.now = 30 / FPS + 1e-3
        player.update(wait=WAIT)
        assert player.finished
        assert frame_number(player.image) == 29  # the last picture stays


def test_a_looping_panel_numbers_frames_on_across_loops(numbered_clip, clock):
    with VideoPlayer(numbered_clip, title="Titan", clock=clock, loop=True) as player:
        for t, index, picture in ((0.5, 15, 15), (1.0, 30, 0), (1.5, 45, 15), (2.9, 87, 27)):
            clock.now = t
            player.update(wait=WAIT)
            assert (player.index, frame_number(player.image)) == (index, picture)
        assert not player.finished


def test_skip_ends_an_intro_at_once(numbered_clip, clock):
    player = VideoPlayer(numbered_clip, title="Titan", clock=clock)
    player.update(wait=WAIT)
    player.skip()
    assert player.finished
    assert not player.thread_alive
    assert not player.update()


def test_pictures_are_scaled_to_the_size_asked_for(numbered_clip, clock):
    with VideoPlayer(numbered_clip, title="Titan", clock=clock, size=(128, 96)) as player:
        clock.now = 5 / FPS
        player.update(wait=WAIT)
        assert player.image.shape == (96, 128, 3)
        assert frame_number(player.image) == 5


def test_the_decoder_waits_on_a_full_queue_instead_of_decoding_ahead(tmp_path, clock):
    clip = write_clip(tmp_path / "long.mp4", frames=120)
    with VideoPlayer(clip, title="Titan", clock=clock, buffer_frames=4) as player:
        player.update(wait=WAIT)
        decoder = player._decoder
        decoder.parked.clear()  # it may have parked before frame 0 was taken
        assert decoder.parked.wait(WAIT)  # the thread found the queue full and waits on it
        # Frame 0 on screen, 1-4 queued, 5 in hand: not 120 frames decoded ahead.
        assert decoder.queue.qsize() == 4
        assert decoder.converted == 6
        assert player.thread_alive


def test_closing_mid_video_leaves_no_thread(numbered_clip, clock):
    """Counted by the players' own threads (by name), so a thread another test left winding
    down cannot change the count."""
    def decoders() -> int:
        return sum(1 for t in threading.enumerate() if t.name == f"video {numbered_clip.name}")

    baseline = decoders()
    players = [VideoPlayer(numbered_clip, title="Titan", clock=clock, loop=True)
               for _ in range(3)]
    assert decoders() == baseline + 3
    for player in players:
        player.update(wait=WAIT)
        player.close()
    assert decoders() == baseline
    assert all(player.finished for player in players)


def test_a_forgotten_player_stops_its_thread_when_collected(numbered_clip, clock):
    import gc

    baseline = threading.active_count()
    player = VideoPlayer(numbered_clip, title="Titan", clock=clock, loop=True)
    player.update(wait=WAIT)
    del player  # no reference cycle: freed at once, without waiting for the cycle collector
    assert threading.active_count() == baseline
    gc.collect()


def test_view_hands_the_renderer_the_current_picture(numbered_clip, clock):
    with VideoPlayer(numbered_clip, title="Titan", clock=clock) as player:
        clock.now = 4 / FPS
        player.update(wait=WAIT)
        view = player.view("panel")
        assert view.key == str(numbered_clip)
        assert view.placement == "panel"
        assert view.image is player.image
        before = view.serial
        clock.now = 5 / FPS
        player.update(wait=WAIT)
        assert player.view().serial == before + 1


def test_numbered_pictures_read_back_exactly():
    assert [frame_number(numbered_picture(n)) for n in (0, 1, 37, 200, 255)] == [0, 1, 37, 200,
                                                                                  255]
    assert np.array_equal(numbered_picture(3)[:, :8], np.full((48, 8, 3), 255, np.uint8))


def test_quitting_the_game_mid_video_exits_cleanly(numbered_clip):
    """A game that quits with a looping panel still playing (no close()) exits at once, rc 0."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    script = (
        "import sys, threading\n"
        "from game.media import VideoPlayer\n"
        f"player = VideoPlayer({str(numbered_clip)!r}, title='Titan', loop=True)\n"
        "player.update(wait=5.0)\n"
        "assert player.thread_alive\n"
        "sys.exit(0)\n"
    )
    done = subprocess.run([sys.executable, "-c", script], cwd=root, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""


def test_an_unexpected_decoder_error_still_falls_back(numbered_clip, clock, monkeypatch):
    from game.media import player as player_module

    def broken(self):
        raise KeyError("a bug, not a bad file")

    monkeypatch.setattr(player_module._Decoder, "_decode", broken)
    messages: list[str] = []
    with VideoPlayer(numbered_clip, title="Titan", clock=clock, report=messages.append) as player:
        assert player.update(wait=WAIT)
        assert player.fallback
        assert messages == [f"video {numbered_clip}: cannot be decoded (KeyError: 'a bug, not a "
                            "bad file'); showing a title card instead"]


def test_a_decoder_thread_that_vanished_is_not_waited_on(numbered_clip, clock, monkeypatch):
    from game.media import player as player_module

    monkeypatch.setattr(player_module._Decoder, "_decode", lambda self: None)  # says nothing
    messages: list[str] = []
    with VideoPlayer(numbered_clip, title="Titan", clock=clock, report=messages.append) as player:
        player._decoder._thread.join(WAIT)
        assert player.update()
        assert player.fallback and "stopped unexpectedly" in messages[0]
