"""A video that cannot be played becomes a title card, said once; the game never stops for it."""

from __future__ import annotations

import logging
import threading
from pathlib import Path

import av
import numpy as np
import pytest
from media_helpers import frame_number, write_clip

from game.media import VideoPlayer, title_card

WAIT = 5.0
SIZE = (64, 48)


def _audio_only(path: Path) -> Path:
    with av.open(str(path), "w", format="mp4") as container:
        stream = container.add_stream("aac", rate=8000)
        tone = (0.3 * np.sin(np.arange(1024) / 5.0)).astype(np.float32)[None, :]
        for n in range(8):
            frame = av.AudioFrame.from_ndarray(tone, format="fltp", layout="mono")
            frame.sample_rate, frame.pts = 8000, n * 1024
            for packet in stream.encode(frame):
                container.mux(packet)
        for packet in stream.encode():
            container.mux(packet)
    return path


def _unknown_codec(path: Path) -> Path:
    """A Matroska video whose codec id no FFmpeg decoder knows: the stream has no codec context."""
    with av.open(str(path), "w", format="matroska") as container:
        stream = container.add_stream("libx264", rate=30)
        stream.width, stream.height = SIZE
        stream.pix_fmt = "yuv420p"
        for n in range(5):
            frame = av.VideoFrame.from_ndarray(np.zeros((SIZE[1], SIZE[0], 3), np.uint8),
                                               format="rgb24")
            frame.pts = n
            for packet in stream.encode(frame):
                container.mux(packet)
        for packet in stream.encode():
            container.mux(packet)
    data = path.read_bytes()
    assert data.count(b"V_MPEG4/ISO/AVC") == 1
    path.write_bytes(data.replace(b"V_MPEG4/ISO/AVC", b"V_SHOOTOUT/NONE"))
    return path


def _cut(source: Path, path: Path, fraction: float) -> Path:
    data = source.read_bytes()
    path.write_bytes(data[:int(len(data) * fraction)])
    return path


def make_bad_file(kind: str, folder: Path) -> Path:
    """One broken video per kind a modder or a bad download could leave in data/videos."""
    path = folder / f"{kind}.mp4"
    if kind == "missing":
        return path
    if kind == "empty":
        path.write_bytes(b"")
    elif kind == "garbage":
        path.write_bytes(np.random.default_rng(7).integers(0, 256, 20000, np.uint8).tobytes())
    elif kind == "text":
        path.write_text("name: Titan\ncolours: [red, white]\n" * 40)
    elif kind == "audio_only":
        _audio_only(path)
    elif kind == "unknown_codec":
        _unknown_codec(path)
    elif kind == "subtitles_only":
        path.write_text("1\n00:00:01,000 --> 00:00:02,000\nGoal!\n\n"
                        "2\n00:00:03,000 --> 00:00:04,000\nSaved!\n")
    elif kind.startswith("index_last_cut_"):
        # The MP4 index (moov) is written last: any cut loses it, so opening fails.
        source = write_clip(folder / f"{kind}_source.mp4", frames=30)
        _cut(source, path, int(kind.rsplit("_", 1)[1]) / 100)
    elif kind.startswith("index_first_cut_"):
        # Index first (+faststart): the file opens and breaks part way through decoding.
        source = write_clip(folder / f"{kind}_source.mp4", frames=30, faststart=True)
        _cut(source, path, int(kind.rsplit("_", 1)[1]) / 100)
    elif kind.startswith("grainy_cut_"):
        # Big packets: the cut lands inside one, and FFmpeg raises inside the decode loop.
        source = write_clip(folder / f"{kind}_source.mp4", frames=30, faststart=True, noise=40)
        _cut(source, path, int(kind.rsplit("_", 1)[1]) / 100)
    else:
        raise ValueError(kind)
    return path


BAD_KINDS = ["missing", "empty", "garbage", "text", "audio_only", "subtitles_only", "unknown_codec",
             "index_last_cut_10", "index_last_cut_50", "index_last_cut_90",
             "index_first_cut_5", "index_first_cut_40", "index_first_cut_80",
             "index_first_cut_98", "grainy_cut_30", "grainy_cut_70"]


def play(player: VideoPlayer, clock, seconds: float, fps: float = 30.0) -> None:
    """Run the player as the game would for `seconds` of (fake) time, one update per frame.

    Each update waits for the decoder's answer about the frame due (the frame, a failure or the
    end: an event, so a busy machine changes nothing), WAIT real seconds at the very most."""
    for n in range(int(seconds * fps) + 1):
        clock.now = n / fps
        player.update(wait=WAIT)


@pytest.mark.parametrize("kind", BAD_KINDS)
def test_a_bad_video_falls_back_to_a_title_card_with_one_message(kind, tmp_path, clock):
    path = make_bad_file(kind, tmp_path)
    messages: list[str] = []
    baseline = threading.active_count()
    player = VideoPlayer(path, title="Titan", clock=clock, size=SIZE, report=messages.append,
                         loop=True)
    play(player, clock, seconds=3.0)
    assert player.fallback
    assert len(messages) == 1, messages
    assert str(path) in messages[0] and "title card" in messages[0]
    assert np.array_equal(player.image, title_card("Titan", SIZE))
    assert not player.finished  # a looping panel keeps its card
    player.close()
    assert threading.active_count() == baseline


@pytest.mark.parametrize("kind", ["missing", "garbage", "audio_only", "index_first_cut_40"])
def test_a_bad_intro_shows_its_card_briefly_then_lets_the_match_start(kind, tmp_path, clock):
    path = make_bad_file(kind, tmp_path)
    with VideoPlayer(path, title="Blitz", clock=clock, size=SIZE, report=lambda m: None,
                     card_seconds=2.0) as player:
        play(player, clock, seconds=1.0)
        assert player.fallback and not player.finished
        play(player, clock, seconds=3.5)
        assert player.finished


def test_a_clip_broken_mid_stream_plays_its_good_frames_first(tmp_path, clock):
    path = make_bad_file("index_first_cut_80", tmp_path)
    messages: list[str] = []
    with VideoPlayer(path, title="Frost", clock=clock, size=SIZE,
                     report=messages.append) as player:
        clock.now = 3 / 30
        player.update(wait=WAIT)
        assert not player.fallback
        assert (player.index, frame_number(player.image)) == (3, 3)
        play(player, clock, seconds=1.5)
        assert player.fallback
        assert "broke off" in messages[0] or "cannot be decoded" in messages[0]


def test_the_problem_names_what_is_wrong(tmp_path, clock):
    reasons = {}
    for kind in ("missing", "empty", "audio_only", "subtitles_only", "garbage", "grainy_cut_70"):
        messages: list[str] = []
        clock.now = 0.0
        player = VideoPlayer(make_bad_file(kind, tmp_path), title="Gale", clock=clock,
                             report=messages.append)
        play(player, clock, seconds=1.5)
        player.close()
        reasons[kind] = messages[0]
    assert "file not found" in reasons["missing"]
    assert "file is empty" in reasons["empty"]
    assert "no video stream (found: audio)" in reasons["audio_only"]
    assert "no video stream (found: subtitle)" in reasons["subtitles_only"]
    assert "cannot be decoded (InvalidDataError" in reasons["grainy_cut_70"]
    assert "not a video FFmpeg can read" in reasons["garbage"]


def test_the_default_report_says_it_once_per_file_for_the_whole_run(tmp_path, clock, caplog):
    path = tmp_path / "velcro_missing.mp4"
    with caplog.at_level(logging.WARNING, logger="game.media.player"):
        for _ in range(5):  # character select makes a new player each time Velcro is highlighted
            VideoPlayer(path, title="Velcro", clock=clock).close()
    lines = [r.getMessage() for r in caplog.records if str(path) in r.getMessage()]
    assert len(lines) == 1 and caplog.records[-1].name == "game.media.player"


def test_a_missing_video_gets_a_card_of_the_default_size(tmp_path, clock):
    with VideoPlayer(tmp_path / "none.mp4", title="Titan", clock=clock,
                     report=lambda m: None) as player:
        assert player.size == (640, 360)
        assert player.image.shape == (360, 640, 3)
        assert player.info is None


def test_a_video_no_decoder_knows_says_so(tmp_path, clock):
    messages: list[str] = []
    with VideoPlayer(make_bad_file("unknown_codec", tmp_path), title="Titan", clock=clock,
                     report=messages.append) as player:
        assert player.fallback and player.info is None
    assert messages == [f"video {tmp_path / 'unknown_codec.mp4'}: unsupported video codec "
                        "(FFmpeg has no decoder for it); showing a title card instead"]
