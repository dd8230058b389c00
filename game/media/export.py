"""Clip export: RGB frames in, an H.264 MP4 out, never a half-written file.

The clip is encoded into a temporary file beside the target (same folder, so the final rename is
atomic on one file system) and renamed over the target only when `close()` succeeds. Cancelling,
or an exception inside a `with ClipWriter(...)` block, deletes the temporary file: a player who
presses Esc mid-export keeps whatever clip was there before, and never gets a broken one.
"""

from __future__ import annotations

import atexit
import os
import sys
import time
from collections.abc import Callable, Iterable
from fractions import Fraction
from pathlib import Path
from typing import TextIO

import av
import numpy as np

from game.settings import partial_clip_name, sweep_partial_clips

_UNFINISHED: set[Path] = set()  # partial clips of this process not yet renamed or removed


@atexit.register
def _remove_unfinished() -> None:
    """Any exit the process survives (sys.exit mid-export, an unhandled error) leaves no
    partial clip; a kill is cleaned by the sweep at the next start."""
    for path in list(_UNFINISHED):
        path.unlink(missing_ok=True)

Progress = Callable[[int, int], None]  # (frames written, frames expected; 0 when unknown)
CLIP_SIZE = (1280, 720)  # an exported replay clip's size when none is asked for


class ProgressBar:
    """A one-line terminal progress bar: `export clip.mp4 [#####.....]  50%  60/120 frames`.

    On a terminal it redraws in place; into a log (not a tty) it writes a line per 25%, so CI
    logs stay short.
    """

    def __init__(self, label: str, stream: TextIO | None = None, width: int = 30) -> None:
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._last_quarter = -1
        self._last_draw = 0.0

    def line(self, done: int, total: int) -> str:
        if total <= 0:
            return f"{self.label} {done} frames"
        fraction = min(1.0, done / total)
        filled = int(fraction * self.width)
        bar = "#" * filled + "." * (self.width - filled)
        return f"{self.label} [{bar}] {fraction * 100:3.0f}%  {done}/{total} frames"

    def __call__(self, done: int, total: int) -> None:
        if self._tty:
            now = time.monotonic()
            if done < total and now - self._last_draw < 0.05:
                return  # at most 20 redraws a second
            self._last_draw = now
            self.stream.write("\r" + self.line(done, total))
            if total and done >= total:
                self.stream.write("\n")
        else:
            quarter = 4 * done // total if total > 0 else done // 100
            if quarter == self._last_quarter:
                return
            self._last_quarter = quarter
            self.stream.write(self.line(done, total) + "\n")
        self.stream.flush()


class ClipWriter:
    """Encode RGB frames (height, width, 3 uint8, top row first) at a fixed rate to H.264 MP4.

    `total_frames` is only for progress (the bar's 100%); the clip holds exactly the frames
    written. H.264 in yuv420p needs an even width and height. `options` go to the encoder
    as well (e.g. {"threads": "1"}: one thread, for clips that must be the same bytes on every
    build, as tools/make_intros.py makes them).
    """

    def __init__(self, path: str | os.PathLike, size: tuple[int, int], fps: int = 60, *,
                 total_frames: int = 0, progress: Progress | None = None, crf: int = 20,
                 preset: str = "veryfast", options: dict[str, str] | None = None) -> None:
        width, height = size
        if width < 2 or height < 2 or width % 2 or height % 2:
            raise ValueError(f"clip size must be even in both directions, not {width}x{height}")
        if not (1 <= fps <= 240):
            raise ValueError(f"clip frame rate must be 1..240, not {fps}")
        self.path = Path(path)
        self.size = (width, height)
        self.fps = int(fps)
        self.total_frames = total_frames
        self.frames = 0
        self._progress = progress
        self.path.parent.mkdir(parents=True, exist_ok=True)
        # Reserve a fresh name with the user's usual permissions (mkstemp would make the clip
        # private to its owner); FFmpeg then writes into it.
        sweep_partial_clips(self.path.parent)  # what a killed export left here
        self.temp_path = self.path.with_name(partial_clip_name(self.path.stem))
        os.close(os.open(self.temp_path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))
        _UNFINISHED.add(self.temp_path)
        tmp = os.fspath(self.temp_path)
        try:
            # +faststart puts the index first, so a clip can be played while it is being copied.
            self._container = av.open(tmp, "w", format="mp4",
                                      options={"movflags": "+faststart"})
            self._stream = self._container.add_stream("libx264", rate=self.fps)
            self._stream.width, self._stream.height = width, height
            self._stream.pix_fmt = "yuv420p"
            self._stream.time_base = Fraction(1, self.fps)
            self._stream.options = {"crf": str(crf), "preset": preset, **(options or {})}
            if options and "threads" in options:
                self._stream.codec_context.thread_count = int(options["threads"])
        except BaseException:
            self.temp_path.unlink(missing_ok=True)
            raise
        self._open = True

    def write(self, image: np.ndarray) -> None:
        """Add one frame; it lasts 1/fps in the clip."""
        if not self._open:
            raise RuntimeError(f"clip {self.path} is already closed")
        width, height = self.size
        if image.shape != (height, width, 3) or image.dtype != np.uint8:
            raise ValueError(f"clip {self.path}: frame must be ({height}, {width}, 3) uint8, "
                             f"not {image.shape} {image.dtype}")
        frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(image), format="rgb24")
        frame.pts = self.frames
        frame.time_base = Fraction(1, self.fps)
        for packet in self._stream.encode(frame):
            self._container.mux(packet)
        self.frames += 1
        if self._progress is not None:
            self._progress(self.frames, self.total_frames)

    def close(self) -> Path:
        """Finish the clip and rename it into place; returns the final path."""
        if not self._open:
            return self.path
        try:
            if self.frames == 0:
                raise ValueError(f"clip {self.path}: no frames were written")
            for packet in self._stream.encode():
                self._container.mux(packet)
            self._container.close()
            self._open = False
            os.replace(self.temp_path, self.path)
            _UNFINISHED.discard(self.temp_path)
        except BaseException:
            self.cancel()
            raise
        return self.path

    def cancel(self) -> None:
        """Drop the clip: close the encoder and delete the temporary file."""
        if self._open:
            self._open = False
            try:
                self._container.close()
            except (av.FFmpegError, OSError, ValueError):
                pass
        self.temp_path.unlink(missing_ok=True)
        _UNFINISHED.discard(self.temp_path)

    def __enter__(self) -> ClipWriter:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        else:
            self.cancel()


def export_clip(pictures: Iterable[np.ndarray], path: str | os.PathLike, size: tuple[int, int],
                fps: int = 60, *, total_frames: int = 0, progress: Progress | None = None,
                cancelled: Callable[[], bool] | None = None) -> Path | None:
    """Encode a stream of pictures (e.g. a replay drawn frame by frame) into an MP4 clip.

    Returns the clip's path, or None when `cancelled()` turned True (the in-game Esc): then no
    clip is written and an older one at `path` is kept. Ctrl+C (KeyboardInterrupt) or any error
    also removes the temporary file, and propagates.
    """
    with ClipWriter(path, size, fps, total_frames=total_frames, progress=progress) as clip:
        for picture in pictures:
            if cancelled is not None and cancelled():
                clip.cancel()
                return None
            clip.write(picture)
    return clip.path
