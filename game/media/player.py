"""Video playback: a decoder thread feeding a bounded queue, and a player that shows frames on time.

Why a thread: decoding a 720p H.264 frame costs 1-2 ms, and the game must not stall on it (nor on a
file that turns out broken). Why a bounded queue: a decoder that runs ahead of the clock would
otherwise fill memory with pictures nobody will see; with a small queue it simply waits.

Timing: frame N is due at N / fps seconds after the player was made, by the clock it was given
(time.monotonic in the game, a fake clock in tests). The player shows the newest frame that is
due, so a slow game drops frames instead of falling behind; the decoder also skips converting
frames that are already late. A looping player numbers frames on across loops, so timing stays
continuous.

Anything wrong with a video (missing, empty, not a video, unsupported codec, broken part way)
becomes a title card with the character's name and one message naming the file; the game goes on.
"""

from __future__ import annotations

import atexit
import logging
import math
import os
import queue
import threading
import time
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import av
import numpy as np

from game.frame import VideoView
from game.media.titlecard import CARD_COLOURS, title_card

Clock = Callable[[], float]
Report = Callable[[str], None]

DEFAULT_SIZE = (640, 360)  # a title card's size when there is no video to take it from
BUFFER_FRAMES = 6  # decoded pictures held ahead of the clock: 6 x 2.7 MB at 720p
FIRST_FRAME_WAIT = 0.1  # s the first update() may wait for frame 0; later ones never wait


class VideoProblem(Exception):
    """A video that cannot be played; the message names the file and says what is wrong."""

    def __init__(self, path: str | os.PathLike, reason: str) -> None:
        super().__init__(f"video {os.fspath(path)}: {reason}")
        self.path = os.fspath(path)
        self.reason = reason


@dataclass(frozen=True)
class VideoInfo:
    width: int
    height: int
    fps: float
    frames: int  # as the container declares it; 0 when it does not say
    codec: str


@dataclass(frozen=True)
class _Picture:
    index: int  # due at index / fps
    image: np.ndarray  # (h, w, 3) uint8, top row first; never changed after it is queued


@dataclass(frozen=True)
class _End:
    last_index: int


@dataclass(frozen=True)
class _Failure:
    reason: str


def _describe(exc: BaseException) -> str:
    text = str(exc) or exc.__class__.__name__
    return f"{exc.__class__.__name__}: {text}"


# Larger frames cost memory for nothing on screen (an 8000x8000 intro peaked at 2.56 GB).
MAX_VIDEO_SIZE = (1920, 1080)


def open_video(path: str | os.PathLike) -> tuple[av.container.InputContainer, av.VideoStream,
                                                 VideoInfo]:
    """Open a file's first video stream, or raise VideoProblem saying why it cannot be played."""
    path = Path(path)
    if not path.is_file():
        raise VideoProblem(path, "file not found")
    if path.stat().st_size == 0:
        raise VideoProblem(path, "file is empty")
    try:
        container = av.open(os.fspath(path))
    except (av.FFmpegError, OSError, ValueError) as exc:
        raise VideoProblem(path, f"not a video FFmpeg can read ({_describe(exc)})") from None
    try:
        if not container.streams.video:
            kinds = sorted({s.type for s in container.streams}) or ["no streams"]
            raise VideoProblem(path, f"has no video stream (found: {', '.join(kinds)})")
        stream = container.streams.video[0]
        context = stream.codec_context
        if context is None:  # FFmpeg knows no decoder for it; the stream then has no size either
            raise VideoProblem(path, "unsupported video codec (FFmpeg has no decoder for it)")
        if not stream.width or not stream.height:
            raise VideoProblem(path, f"unsupported video codec {context.name!r}")
        if stream.width > MAX_VIDEO_SIZE[0] or stream.height > MAX_VIDEO_SIZE[1]:
            raise VideoProblem(path, f"the video is {stream.width}x{stream.height}; a video may "
                               f"be at most {MAX_VIDEO_SIZE[0]}x{MAX_VIDEO_SIZE[1]} (the "
                               "intros are 640x360)")
        rate = stream.average_rate or stream.guessed_rate or stream.base_rate
        fps = float(rate) if rate else 0.0
        if not (1.0 <= fps <= 240.0):
            raise VideoProblem(path, f"frame rate {fps:g} is outside 1..240 fps")
        info = VideoInfo(stream.width, stream.height, fps, int(stream.frames or 0), context.name)
        return container, stream, info
    except VideoProblem:
        container.close()
        raise
    except (av.FFmpegError, ValueError) as exc:
        container.close()
        raise VideoProblem(path, f"unsupported video ({_describe(exc)})") from None


class _Decoder:
    """The thread that decodes one video into the queue. Holds no reference to the player.

    Everything it hands over goes through the queue, so the player reads nothing half-made; `due`
    is the one value the player writes for it (a plain int: reads and writes are atomic).
    """

    def __init__(self, path: Path, container, stream, info: VideoInfo, size: tuple[int, int],
                 loop: bool, buffer_frames: int) -> None:
        self.path = path
        self.queue: queue.Queue = queue.Queue(maxsize=max(1, buffer_frames))
        self.due = 0
        self._container = container
        self._stream = stream
        self._info = info
        self._size = size
        self._loop = loop
        self.converted = 0  # pictures made (frames not skipped as late)
        self.parked = threading.Event()  # set once the queue was full and the thread waited
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"video {path.name}", daemon=True)
        _live_decoders.add(self)
        self._thread.start()

    @property
    def alive(self) -> bool:
        return self._thread.is_alive()

    def stop(self, timeout: float = 2.0) -> None:
        """Ask the thread to end and wait for it; safe to call more than once, from any thread."""
        self._stop.set()
        self._drain()  # wakes a put() blocked on a full queue
        if self._thread.is_alive() and threading.current_thread() is not self._thread:
            self._thread.join(timeout)
        self._drain()  # let go of the pictures
        _live_decoders.discard(self)

    def _drain(self) -> None:
        try:
            while True:
                self.queue.get_nowait()
        except queue.Empty:
            pass

    def _put(self, item) -> bool:
        while not self._stop.is_set():
            try:
                self.queue.put(item, timeout=0.1)
                return True
            except queue.Full:
                self.parked.set()
        return False

    def _run(self) -> None:
        try:
            self._decode()
        except Exception as exc:  # whatever a broken file does to FFmpeg, the game goes on
            if not self._stop.is_set():
                self._put(_Failure(f"cannot be decoded ({_describe(exc)})"))
        finally:
            try:
                self._container.close()
            except (av.FFmpegError, OSError):
                pass

    def _decode(self) -> None:
        width, height = self._size
        fps = self._info.fps
        base = 0  # index of the first frame of this pass (loops continue the numbering)
        while not self._stop.is_set():
            count = 0
            first_time: float | None = None
            last = base - 1
            for frame in self._container.decode(self._stream):
                if self._stop.is_set():
                    return
                if frame.time is not None and first_time is None:
                    first_time = frame.time
                if frame.time is not None:
                    index = base + round((frame.time - first_time) * fps)
                else:
                    index = base + count
                index = max(index, last + 1)  # strictly increasing, whatever the timestamps say
                count += 1
                last = index
                if index < self.due:
                    continue  # already late: never shown, so not worth converting
                image = frame.to_ndarray(format="rgb24", width=width, height=height)
                self.converted += 1
                if not self._put(_Picture(index, np.ascontiguousarray(image))):
                    return
            if count == 0:
                self._put(_Failure("has no video frames"))
                return
            if self._info.frames and count < self._info.frames:
                self._put(_Failure(f"broke off after {count} of {self._info.frames} frames"))
                return
            if not self._loop:
                self._put(_End(last))
                return
            base = last + 1
            self._container.seek(0)


_live_decoders: weakref.WeakSet[_Decoder] = weakref.WeakSet()


@atexit.register
def _stop_all_decoders() -> None:
    """At exit, stop decoders still running so no thread is inside FFmpeg while Python unwinds."""
    for decoder in list(_live_decoders):
        decoder.stop(timeout=0.5)


_reported: set[str] = set()
_reported_lock = threading.Lock()


def report_once(message: str, *, key: str | None = None) -> None:
    """Log a video problem once per file for the whole run.

    Character select makes a new player each time a character is highlighted; the player of a
    broken file must not say so again each time.
    """
    key = key or message
    with _reported_lock:
        if key in _reported:
            return
        _reported.add(key)
    logging.getLogger(__name__).warning(message)


class VideoPlayer:
    """Plays one video (or its title card) against a clock; no GL, no pygame.

    Call `update()` once per drawn frame; when it returns True, `image` is a new picture to
    upload (`game.render.video_texture.VideoTexture.show` does both). `finished` turns True when
    a play-once video has shown its last frame for its full 1/fps, was skipped, or was closed.
    """

    def __init__(self, path: str | os.PathLike, *, title: str, loop: bool = False,
                 size: tuple[int, int] | None = None, clock: Clock = time.monotonic,
                 colours: tuple[tuple[float, float, float], tuple[float, float, float]]
                 | None = None, report: Report | None = None, card_seconds: float = 2.0,
                 buffer_frames: int = BUFFER_FRAMES) -> None:
        self.path = Path(path)
        self.title = title
        self.loop = loop
        self.colours = colours
        self.card_seconds = card_seconds
        self.problem: str | None = None  # the message reported, once the video failed
        self.index = -1  # frame shown now; -1 before the first one (and for a title card)
        self.dropped = 0  # frames whose time came and went while a later one was shown
        self.finished = False
        self.serial = 0  # goes up each time `image` is a new picture
        self._clock = clock
        key = os.fspath(self.path.resolve())  # not `self`: no cycle keeps a lost player alive
        self._report = report if report is not None else (
            lambda message: report_once(message, key=key))
        self._decoder: _Decoder | None = None
        self._pending: _Picture | None = None
        self._end: _End | None = None
        self._card_until = math.inf
        self._changed = False
        self._waited_first = False
        self._start = clock()
        try:
            container, stream, info = open_video(self.path)
        except VideoProblem as problem:
            self.info: VideoInfo | None = None
            self.size = size or DEFAULT_SIZE
            self.fps = 30.0
            self.image = self._fall_back(problem.reason, now=0.0)
            return
        self.info = info
        self.size = size or (info.width, info.height)
        self.fps = info.fps
        # Until frame 0 arrives (a millisecond or so) the player shows black, not a title card.
        self.image = np.zeros((self.size[1], self.size[0], 3), dtype=np.uint8)
        self._decoder = _Decoder(self.path, container, stream, info, self.size, loop,
                                 buffer_frames)
        weakref.finalize(self, self._decoder.stop, 0.5)

    @classmethod
    def for_character(cls, character, *, loop: bool = False, **options) -> VideoPlayer:
        """The player for a game.content Character: its video, name and colours (shirt, gloves).

        A character whose YAML names no video gets its title card, reported like a missing file.
        """
        colours = getattr(character, "colours", {}) or {}
        pair = (colours.get("shirt", CARD_COLOURS[0]), colours.get("gloves", CARD_COLOURS[1]))
        video = character.video
        if video is None:
            source = getattr(character, "source", character.name)
            video = Path(f"{source} (names no video)")
        return cls(video, title=character.name, loop=loop, colours=pair, **options)

    # --- state --------------------------------------------------------------------------------

    @property
    def fallback(self) -> bool:
        """True while the title card stands in for the video."""
        return self.problem is not None

    @property
    def thread_alive(self) -> bool:
        return self._decoder is not None and self._decoder.alive

    def elapsed(self) -> float:
        return self._clock() - self._start

    # --- playing ------------------------------------------------------------------------------

    def update(self, wait: float = 0.0) -> bool:
        """Move to the frame due now; True when `image` changed and should be uploaded.

        wait > 0 blocks up to that many real seconds for the due frame to be decoded (tests
        use it to stay deterministic); the game calls it with 0 and never blocks.
        """
        changed, self._changed = self._changed, False
        if self.finished:
            return changed
        now = self.elapsed()
        if self.fallback:
            if not self.loop and now >= self._card_until:
                self.finished = True
            return changed
        assert self._decoder is not None
        if not self._waited_first:
            # Once, for frame 0 (a few ms to open and decode): a screen that has just opened
            # shows the video's first picture rather than a black flash.
            self._waited_first = True
            wait = max(wait, FIRST_FRAME_WAIT)
        due = math.floor(now * self.fps + 1e-6)
        self._decoder.due = due
        newest: _Picture | None = None
        deadline = time.monotonic() + wait
        while self._end is None:
            item = self._pending
            self._pending = None
            if item is None:
                item = self._take(deadline)
                if item is None:
                    if not self._decoder.alive and self._decoder.queue.empty():
                        # Ended without saying why (it should not): never wait on it forever.
                        self.image = self._fall_back("decoder stopped unexpectedly", now)
                        return True
                    break
            if isinstance(item, _Failure):
                self.image = self._fall_back(item.reason, now)
                return True
            if isinstance(item, _End):
                self._end = item
                break
            if item.index > due:
                self._pending = item
                break
            newest = item
            if item.index == due:
                break
        if newest is not None:
            self.dropped += newest.index - self.index - 1
            self.index = newest.index
            self.image = newest.image
            self.serial += 1
            changed = True
        if self._end is not None and now >= (self._end.last_index + 1) / self.fps:
            self.finished = True
            self._decoder.stop()
        return changed

    def _take(self, deadline: float):
        assert self._decoder is not None
        remaining = deadline - time.monotonic()
        try:
            if remaining > 0:
                return self._decoder.queue.get(timeout=remaining)
            return self._decoder.queue.get_nowait()
        except queue.Empty:
            return None

    def _fall_back(self, reason: str, now: float) -> np.ndarray:
        """Report the problem (once) and show the title card instead."""
        self.problem = f"video {os.fspath(self.path)}: {reason}; showing a title card instead"
        self._report(self.problem)
        self._card_until = now + self.card_seconds
        self._changed = True
        self.serial += 1
        if self._decoder is not None:
            self._decoder.stop()
        primary, secondary = self.colours or CARD_COLOURS
        return title_card(self.title, self.size, primary=primary, secondary=secondary)

    def view(self, placement: str = "full") -> VideoView:
        """What the renderer needs this frame (call after update())."""
        return VideoView(key=os.fspath(self.path), image=self.image, serial=self.serial,
                         placement=placement)

    def skip(self) -> None:
        """End a play-once intro now (any key before a match)."""
        self.finished = True
        self.close()

    def close(self) -> None:
        """Stop the decoder thread and wait for it; the player shows its last picture."""
        self.finished = True
        if self._decoder is not None:
            self._decoder.stop()

    def __enter__(self) -> VideoPlayer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
