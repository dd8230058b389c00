"""Export the kick just shown while the game goes on: a child process renders and encodes it.

Why a process, not a thread: the export draws with its own offscreen GL context at the clip's
size, which must not share (or stall) the game window's context, and it runs the physics again
in full; in a process it keeps its own GIL too. The child is `python -m game.replay_export`
with machine-readable progress on stdout, which a reader thread turns into `fraction` for the
replay screen's HUD.

Quitting the game mid-export sends the child SIGTERM: it deletes its temporary file, so no
broken clip is left, and the game waits for it briefly (atexit), so no process is left either.
"""

from __future__ import annotations

import atexit
import os
import subprocess
import sys
import tempfile
import threading
import time
import weakref
from pathlib import Path

from game.media.export import CLIP_SIZE, ProgressBar


def clips_folder() -> Path:
    """Where exported clips go: beside the game's saved replays, in the user's data folder."""
    from game.settings import user_data_dir

    return user_data_dir() / "clips"


def one_kick_replay(result, sides, physics: str = "", earlier=()):
    """A game.replay.Replay for the child to render: this kick (a KickResult) last, after the
    match's `earlier` KickResults, whose outcomes give the clip's scoreboard (the child renders
    only the last kick: `--only-last`)."""
    from game import replay as replay_files

    kicks = [replay_files.ReplayKick(r.setup, list(r.inputs), r.outcome, list(r.ball_hex),
                                     list(r.activations)) for r in (*earlier, result)]
    match = replay_files.ReplayMatch(result.setup.seed, result.setup.preset, tuple(sides), kicks)
    return replay_files.Replay(physics, [match])


class BackgroundExport:
    """One clip being made by a child process; poll `fraction`, `done`, `message`."""

    def __init__(self, replay, clip: str | os.PathLike, size: tuple[int, int] = CLIP_SIZE,
                 *, terminal: bool = True) -> None:
        from game import replay as replay_files

        self.clip = Path(clip)
        # The same bar as the command line's, on the game's terminal (off in tests).
        self._bar = ProgressBar(f"export {self.clip.name}") if terminal else None
        self.size = size
        self.done_frames = 0
        # a guess until the child's first progress line says exactly (it plays the physics)
        last = replay_files.replay_kicks(replay, only_last=True)
        self.total_frames = replay_files.estimated_frames(last)
        self.returncode: int | None = None
        self.error = ""
        self._finished = threading.Event()
        self.started = threading.Event()  # the first frame is encoded
        self.clip.parent.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(prefix=".export.", suffix=".json", dir=self.clip.parent)
        os.close(fd)
        self._replay_path = Path(name)
        replay_files.save(replay, self._replay_path)
        env = dict(os.environ)
        env.pop("SDL_VIDEODRIVER", None)  # the child picks the offscreen route itself
        env.pop("PYOPENGL_PLATFORM", None)
        root = Path(__file__).resolve().parents[2]
        # stderr goes to a file, not a pipe: a chatty child can never block on a full pipe.
        self._errors = tempfile.TemporaryFile(mode="w+", encoding="utf-8")
        self._process = subprocess.Popen(
            [sys.executable, "-m", "game.replay_export", "--replay", str(self._replay_path),
             "--export", str(self.clip), "--size", f"{size[0]}x{size[1]}",
             "--progress", "machine", "--only-last"],
            cwd=root, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
            stderr=self._errors, text=True)
        self._reader = threading.Thread(target=self._read, name=f"export {self.clip.name}",
                                        daemon=True)
        self._reader.start()
        _live_exports.add(self)

    def _read(self) -> None:
        """Progress lines `progress DONE TOTAL` until the child ends; then its verdict."""
        assert self._process.stdout is not None
        for line in self._process.stdout:
            parts = line.split()
            if len(parts) == 3 and parts[0] == "progress":
                self.done_frames, self.total_frames = int(parts[1]), int(parts[2])
                self.started.set()
                if self._bar is not None:
                    self._bar(self.done_frames, self.total_frames)
        self.returncode = self._process.wait()
        self._errors.seek(0)
        errors = self._errors.read()
        self._errors.close()
        if self.returncode != 0:
            lines = [line for line in errors.splitlines() if line.strip()]
            self.error = lines[-1] if lines else f"exit status {self.returncode}"
        self._replay_path.unlink(missing_ok=True)
        _live_exports.discard(self)
        self._finished.set()
        if self._bar is not None:
            print(f"shootout: {self.message}", file=self._bar.stream, flush=True)

    @property
    def done(self) -> bool:
        return self._finished.is_set()

    @property
    def ok(self) -> bool:
        return self.done and self.returncode == 0

    @property
    def fraction(self) -> float:
        return self.done_frames / self.total_frames if self.total_frames else 0.0

    @property
    def message(self) -> str:
        """One line for the HUD."""
        if not self.done:
            return f"Exporting clip {self.fraction * 100:3.0f}%"
        if self.ok:
            return f"Clip saved: {self.clip}"
        if self.returncode == 130:
            return "Export cancelled"
        return f"Export failed: {self.error}"

    def wait(self, timeout: float | None = None) -> bool:
        """Block until the child has ended (tests, and quitting); True if it has."""
        return self._finished.wait(timeout)

    def cancel(self, timeout: float = 10.0) -> None:
        """Stop the child; it removes its temporary clip, so none is left half-written."""
        if self._process.poll() is None:
            self._process.terminate()
        if not self._finished.wait(timeout):
            self._process.kill()
            self._finished.wait(timeout)


_live_exports: weakref.WeakSet[BackgroundExport] = weakref.WeakSet()


@atexit.register
def _cancel_live_exports() -> None:
    """Quitting the game mid-export: stop each child and give it a moment to clean up."""
    deadline = time.monotonic() + 10.0
    for export in list(_live_exports):
        export.cancel(timeout=max(0.1, deadline - time.monotonic()))
