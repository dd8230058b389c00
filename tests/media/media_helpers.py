"""Helpers for the media tests: small clips whose frames say their own number, a fake clock."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import av
import numpy as np

BITS = 8  # frame number written as 8 black/white columns, 8 px each: survives H.264 intact
CLIP_SIZE = (64, 48)


def numbered_picture(n: int, size: tuple[int, int] = CLIP_SIZE) -> np.ndarray:
    width, height = size
    image = np.full((height, width, 3), 40, dtype=np.uint8)
    column = width // BITS
    for bit in range(BITS):
        if n >> bit & 1:
            image[:, bit * column:(bit + 1) * column] = 255
        else:
            image[:, bit * column:(bit + 1) * column] = 0
    return image


def frame_number(image: np.ndarray) -> int:
    """Read back the number numbered_picture() drew (from the middle of each column)."""
    width = image.shape[1]
    column = width // BITS
    n = 0
    for bit in range(BITS):
        middle = image[:, bit * column + column // 4:(bit + 1) * column - column // 4]
        if middle.mean() > 128:
            n |= 1 << bit
    return n


def write_clip(path: Path, frames: int = 30, fps: int = 30, size: tuple[int, int] = CLIP_SIZE,
               faststart: bool = False, noise: int = 0) -> Path:
    """An H.264 MP4 of numbered frames, encoded here directly with PyAV (not via ClipWriter).

    noise > 0 adds seeded grain of that amplitude: bigger packets, so a cut lands inside one.
    """
    rng = np.random.default_rng(0)
    options = {"movflags": "+faststart"} if faststart else {}
    with av.open(str(path), "w", format="mp4", options=options) as container:
        stream = container.add_stream("libx264", rate=fps)
        stream.width, stream.height = size
        stream.pix_fmt = "yuv420p"
        stream.options = {"crf": "18", "preset": "veryfast"}
        for n in range(frames):
            picture = numbered_picture(n, size)
            if noise:
                grain = rng.integers(-noise, noise + 1, picture.shape)
                picture = np.clip(picture.astype(np.int16) + grain, 0, 255).astype(np.uint8)
            frame = av.VideoFrame.from_ndarray(picture, format="rgb24")
            frame.pts = n
            frame.time_base = Fraction(1, fps)
            for packet in stream.encode(frame):
                container.mux(packet)
        for packet in stream.encode():
            container.mux(packet)
    return path


class FakeClock:
    """A clock the test moves by hand: `clock.now = 2.0`."""

    def __init__(self, now: float = 0.0) -> None:
        self.now = now

    def __call__(self) -> float:
        return self.now


def one_kick_replay(path: Path):
    """Save a replay of one CPU kick to `path`; returns (the KickResult, the sides).

    Recorded on the match package's quick stand-in world; an export re-simulates it for real.
    """
    from game import replay as replay_files
    from game.input.actions import Controls
    from game.match.session import MatchSession, Side
    from game.testing import standin

    session = MatchSession((Side("A", cpu="hard"), Side("B", cpu="hard")), seed=3,
                           preset="low", world_factory=standin.world_for)
    idle = [Controls(), Controls()]
    for _ in range(60 * 60):
        session.step(idle)
        if session.kick.phase == "done":
            break
    match = replay_files.match_from_session(session)
    assert len(match.kicks) == 1
    replay_files.save(replay_files.Replay("standin", [match]), path)
    return session.results[0], session.sides
