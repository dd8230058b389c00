"""The first screen, and the physics kernels numba compiles (or loads from its cache) behind it.

Headless runs load the title's kernels here on the main thread, one task per fixed step, so they
stay deterministic frame for frame, and the match's where their first match steps.

A window does not wait for any kernel (issue 19). The loading screen starts one background
thread (`Warmup`) and loads the characters and sounds meanwhile; the title menu opens as soon
as they are in. The thread builds the title's backdrop world and steps it twice (a flag),
hands it to the title, whose flag appears then, and loads the match's kernels after it. It
tries numba's cache first; on a cold start (a kernel missing there) two worker processes
compile the title's and the match's kernels into that cache (game.states.kernel_workers) and
the thread loads them from it. Until it is done the title shows what is compiling and how far
it is (`Warmup.progress`: a fraction that never goes back and reaches 1), holds a pick that
would open a screen with physics until the title's kernels are in (`Warmup.title_ready`), and
character select holds the match until all are (`Warmup.done`).

The time from start to the title's first frame is measured and split by part
(`App.startup_split`, game.app), reported in the headless summary and logged; never asserted.
"""

from __future__ import annotations

import contextlib
import logging
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import TYPE_CHECKING

from game.frame import Frame, MenuView
from game.states.base import State

if TYPE_CHECKING:
    from game.states.host import StateHost

PHYSICS_PACKAGE = "game.physics"
WARMUP_FPS = 12  # the window's frame cap while a cold start's workers compile (Warmup.frame_cap)
ROOT = Path(__file__).resolve().parents[2]  # where `python -m game...` finds this game
log = logging.getLogger(__name__)


def kernel_progress(exclude: tuple[str, ...] = ()) -> tuple[int, int]:
    """(compiled, total) numba kernels of game.physics imported so far, but those of the
    modules named in `exclude` (a springs match compiles none of game.physics.xpbd's) and the
    kernels it names as module.name.

    A kernel counts once it has a compiled signature (compiled now or loaded from the cache);
    kernels inlined into their callers are never compiled on their own and are not counted.
    Read by duck type (a dispatcher has `signatures` and `py_func`) so no numba import is
    needed here.
    """
    compiled = total = 0
    for name, module in list(sys.modules.items()):
        if module is None or name in exclude or not (name == PHYSICS_PACKAGE
                                                     or name.startswith(PHYSICS_PACKAGE + ".")):
            continue
        for value in list(vars(module).values()):
            if not (hasattr(value, "signatures") and hasattr(value, "py_func")):
                continue
            if value.py_func.__module__ != name:
                continue  # imported from another module: counted there
            if getattr(value, "targetoptions", {}).get("inline") == "always":
                continue
            if f"{name}.{value.py_func.__name__}" in exclude:
                continue
            total += 1
            compiled += bool(value.signatures)
    return compiled, total


class ColdCache(Exception):
    """A kernel is not in numba's cache (raised while a CompileWatch is `refusing`)."""


class CompileWatch:
    """Which game.physics kernel numba is compiling now, and how many it has compiled, from
    numba's "numba:compile" events (sent only on a cache miss: a kernel loaded from the cache
    is not a compile). One per process (`compile_watch()`).

    While `refusing`, a cache miss raises ColdCache before numba compiles anything (and sets
    `refused`): a window's Warmup tries the cache first that way, and hands what is missing to
    its worker processes."""

    def __init__(self) -> None:
        self.compiling: list[str] = []  # the kernels being compiled, outermost first
        self.compiled = 0  # game.physics kernels compiled in this process (cache misses)
        self.seconds: dict[str, float] = {}  # per kernel: seconds its compile took, callees in
        self.own_seconds: dict[str, float] = {}  # ... without the callees compiled inside it
        self.signatures: dict[str, int] = {}  # per kernel: signatures compiled
        self.refuse = False
        self.refused = ""  # the kernel a refusal stopped ("": none)
        self._started: list[float] = []
        self._inner: list[float] = []  # per compile open: seconds its callees' compiles took
        self.clock = time.perf_counter  # what the seconds are read on (a bench: CPU time)

    @contextlib.contextmanager
    def refusing(self):
        """Within: a physics kernel missing from the cache raises ColdCache, not compiles."""
        self.refuse, self.refused = True, ""
        try:
            yield self
        finally:
            self.refuse = False

    @staticmethod
    def physics_name(event) -> str | None:
        """The game.physics kernel a "numba:compile" event is about, else None."""
        func = getattr(event.data.get("dispatcher"), "py_func", None)
        module = getattr(func, "__module__", "") or ""
        if not module.startswith(PHYSICS_PACKAGE):
            return None  # numba's own helpers, compiled for a kernel: named by the kernel
        return func.__name__

    def on_start(self, event) -> None:
        name = self.physics_name(event)
        if name is not None and self.refuse:
            self.refused = name
            raise ColdCache(name)
        if name is not None:
            self.compiling.append(name)
            self._started.append(self.clock())
            self._inner.append(0.0)

    def on_end(self, event) -> None:
        name = self.physics_name(event)
        if name is not None and self.compiling and self.compiling[-1] == name:
            self.compiling.pop()
            spent = self.clock() - self._started.pop()
            own = spent - self._inner.pop()
            if self._inner:
                self._inner[-1] += spent
            self.seconds[name] = round(self.seconds.get(name, 0.0) + spent, 3)
            self.own_seconds[name] = round(self.own_seconds.get(name, 0.0) + own, 3)
            self.signatures[name] = self.signatures.get(name, 0) + 1
            self.compiled += 1

    @property
    def current(self) -> str:
        return self.compiling[-1] if self.compiling else ""


_WATCH: CompileWatch | None = None


def compile_watch() -> CompileWatch:
    """The process's CompileWatch, registered with numba the first time (imports numba)."""
    global _WATCH
    if _WATCH is None:
        from numba.core import event

        watch = CompileWatch()

        class _Listener(event.Listener):
            def on_start(self, ev) -> None:
                watch.on_start(ev)

            def on_end(self, ev) -> None:
                watch.on_end(ev)

        event.register("numba:compile", _Listener())
        _WATCH = watch
    return _WATCH


def warm_title_kernels(preset: str) -> str:
    """Compile (or load) the kernels the title menu's backdrop steps: its scene's world,
    stepped twice (a flag: 11 of the 20 kernels a match needs, about half the cold compile
    time). Returns the physics' source name."""
    from game.match.session import PHYSICS_SOURCE

    title_backdrop(preset)
    return PHYSICS_SOURCE


def title_backdrop(preset: str):
    """The title's Backdrop, built and stepped twice: every kernel it steps is loaded."""
    from game.states.backdrop import Backdrop

    backdrop = Backdrop("menu", preset=preset)
    for _ in range(2):
        backdrop.step()
    return backdrop


def warm_match_kernels(preset: str) -> str:
    """Build a match world and kick once: every kernel a match calls compiles (or loads)
    now, not mid-kick. Returns the physics' source name."""
    from game.match.kick import KickSetup
    from game.match.session import PHYSICS_SOURCE, default_keeper, make_world
    from game.physics.world import Shot

    world = make_world(KickSetup(index=0, kicker=0, seed=0, keeper=default_keeper(),
                                 preset=preset))
    world.reset()
    world.kick(Shot(speed=25.0, aim_x=1.0, aim_y=1.0, spin=(0.0, 5.0, 0.0)))
    world.keeper_dive("left")
    for _ in range(3):
        world.step()
    return PHYSICS_SOURCE


class Warmup:
    """A window's physics kernels, behind the screens: compiled cold by two worker processes
    (game.states.kernel_workers: the title's and the match's, both cores at work), then loaded
    from numba's cache on one background thread of the game, the title's backdrop first
    (built and stepped there, then taken by the title, `take_title_backdrop`), then the match's.

    numba compiles under one lock, so a screen that needs a kernel before it is ready waits
    for it inside its first step and never runs half-compiled code; the screens that would
    (character select, the match) wait on `title_ready` / `done` instead, showing `status`.
    A worker that cannot start or fails changes nothing but the time: the thread then
    compiles what is missing itself. A failure here is said once and shows again where the
    game calls the kernel. Times are perf_counter readings.
    """

    def __init__(self, preset: str, workers: bool = True) -> None:
        """workers=False: a cold start compiles on the thread alone (as before the workers)."""
        self.preset = preset
        self.use_workers = workers
        self.started: float | None = None
        self.title_ready_at: float | None = None  # when the title's kernels were all in
        self.done_at: float | None = None  # when the match's were too (or it failed)
        self.source = ""  # the physics' source name, once known
        self.error: BaseException | None = None
        self.watch: CompileWatch | None = None
        self.workers: dict[str, subprocess.Popen] = {}
        self.worker_compiles: dict[str, float] = {}  # kernel -> seconds a worker compiled it
        self.worker_seconds: dict[str, tuple[float, float]] = {}  # worker -> (CPU, lock wait)
        self._worker_total = 0
        self._worker_current: dict[str, list[str]] = {}  # worker -> its compiles, outermost first
        self._readers: dict[str, threading.Thread] = {}
        self._ready: dict[str, threading.Event] = {}  # worker -> its part is in, or it ended
        self._said_ready: set[str] = set()  # the workers that said their part is in
        self._stopping = False  # stop_workers was called: their end is no failure
        self._locks: Path | None = None  # the workers' lock files (a folder of their own)
        self._errors = None  # the workers' stderr (a temporary file: a pipe could fill)
        self._backdrop = None
        self._taken = False
        self._shown = 0.0
        self.thread = threading.Thread(target=self._run, name="shootout-kernels", daemon=True)

    def start(self) -> Warmup:
        """Start the thread (once: a second call does nothing)."""
        if self.started is None:
            self.started = time.perf_counter()
            self.thread.start()
        return self

    def _run(self) -> None:
        try:
            self.watch = compile_watch()
            self._backdrop = self._load("title", lambda: title_backdrop(self.preset))
            self.title_ready_at = time.perf_counter()
            self.source = self._load("match", lambda: warm_match_kernels(self.preset))
        except Exception as exc:  # the screen calling the kernel raises it on the main thread
            self.error = exc
            log.warning("loading the physics kernels failed: %s", exc)
        finally:
            if self.title_ready_at is None:
                self.title_ready_at = time.perf_counter()
            self.done_at = time.perf_counter()
            self.stop_workers()
            self._close()

    def _load(self, part: str, load):
        """`load()` (the title's or the match's warm-up), from numba's cache; on the first
        kernel missing there, the workers for this part and the ones after it start, and it
        loads once this part's worker has compiled its kernels (a warm start starts none)."""
        if self.use_workers and part not in self.workers:
            try:
                with self.watch.refusing():
                    return load()
            except Exception:
                if not self.watch.refused:
                    raise
            log.info("%s kernels not in the cache (%s first): compiling them in workers",
                     part, self.watch.refused)
            self._start_workers(part)
        self._wait_for(part)
        return load()

    def _start_workers(self, first: str) -> None:
        """The workers for `first` and the parts after it, on one lock folder; the cache is
        made true to the sources first (kernel_cache), so none clears what another wrote."""
        from game.physics import kernel_cache
        from game.states import kernel_workers

        kernel_cache.ensure_fresh()
        if self._errors is None:
            self._errors = tempfile.TemporaryFile("w+")
            self._locks = Path(tempfile.mkdtemp(prefix="shootout-kernel-locks-"))
        locks = self._locks
        for part in kernel_workers.PARTS[kernel_workers.PARTS.index(first):]:
            if part in self.workers:
                continue
            try:
                worker = subprocess.Popen(
                    [sys.executable, "-m", "game.states.kernel_workers", part, self.preset,
                     str(locks)], cwd=ROOT, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                    stderr=self._errors, text=True)
            except OSError as exc:
                log.warning("no kernel worker for the %s (%s): compiling here", part, exc)
                continue
            self.workers[part] = worker
            self._ready[part] = threading.Event()
            reader = threading.Thread(target=self._read, args=(part, worker), daemon=True,
                                      name=f"shootout-kernels-{part}")
            self._readers[part] = reader
            reader.start()

    def _read(self, part: str, worker: subprocess.Popen) -> None:
        try:
            for line in worker.stdout:
                self.read_line(part, line)
        finally:
            self._ready[part].set()  # ended (or failed): nothing more to wait for

    def read_line(self, part: str, line: str) -> None:
        """One line of a worker's report (game.states.kernel_workers)."""
        word, _, rest = line.strip().partition(" ")
        if word == "total" and rest.isdigit():
            self._worker_total = max(self._worker_total, int(rest))
        elif word == "done":
            try:
                cpu, wait = (float(v) for v in rest.split())
            except ValueError:
                return
            self.worker_seconds[part] = (cpu, wait)
        elif word == "ready" and part in self._ready:
            self._said_ready.add(part)  # it goes on compiling kernels for the other part
            self._ready[part].set()
        elif word == "start":
            self._worker_current.setdefault(part, []).append(rest)
        elif word == "end":
            name, _, seconds = rest.partition(" ")
            try:
                self.worker_compiles[name] = round(self.worker_compiles.get(name, 0.0)
                                                   + float(seconds), 3)
            except ValueError:
                pass
            compiling = self._worker_current.get(part)
            if compiling:
                compiling.pop()

    def _wait_for(self, part: str) -> None:
        """Until that worker has compiled its part (it says `ready`, then helps the other) or
        ended (none: at once); a failed one is said, its kernels then compile here."""
        worker = self.workers.get(part)
        if worker is None:
            return
        self._ready[part].wait()
        if part in self._said_ready:
            return
        self._readers[part].join()
        code = worker.wait()
        if code != 0 and not self._stopping:
            self._errors.seek(0)
            log.warning("the %s kernel worker failed (exit %s): compiling here. %s", part,
                        code, self._errors.read().strip()[-400:])

    def stop_workers(self) -> None:
        """End the workers still running (the game is quitting, or the thread failed): a
        kernel they were compiling is not cached (numba writes each file whole, then renames
        it into place) and compiles on the next start."""
        self._stopping = True
        for worker in list(self.workers.values()):
            if worker.poll() is None:
                worker.kill()
            worker.wait()

    def _close(self) -> None:
        for worker in self.workers.values():
            worker.stdout.close()
        if self._errors is not None:
            self._errors.close()
        if self._locks is not None:
            shutil.rmtree(self._locks, ignore_errors=True)

    def frame_cap(self, fps: int) -> int:
        """The most frames a second the window should draw (0: no cap) while this runs: at
        most WARMUP_FPS while its workers compile, so the two cores go to them (the title
        alone drew at 60 fps for about half a core under Xvfb, and a windowed cold start had its
        kernels in at 25 s at 12 fps against 35 s at 30); `fps` otherwise."""
        if self.done or not self.workers:
            return fps
        return min(fps, WARMUP_FPS) if fps else WARMUP_FPS

    @property
    def title_ready(self) -> bool:
        """The title's kernels are in (or loading them failed): screens with flags may open."""
        return self.title_ready_at is not None

    @property
    def done(self) -> bool:
        """Every kernel a match needs is in (or loading them failed): a match may start."""
        return self.done_at is not None

    def take_title_backdrop(self):
        """The title's backdrop the thread built, once it is ready and only once (a later
        title builds its own: its kernels are loaded by then); else None."""
        if not self.title_ready or self._taken:
            return None
        self._taken = True
        return self._backdrop

    def compiled(self) -> int:
        """Physics kernels compiled so far, by the workers and in this process."""
        here = set(self.watch.seconds) if self.watch is not None else set()
        return len(here | set(self.worker_compiles))

    def progress(self) -> tuple[float, str]:
        """(how far, 0..1, never less than last time and 1 once done; what it is doing)."""
        if self.done:
            return 1.0, "ready"
        compiled, total = kernel_progress()
        if self._worker_total:  # the workers know every kernel: this process has few yet
            compiled, total = self.compiled(), self._worker_total
        self._shown = max(self._shown, min(compiled / total, 0.99) if total else 0.0)
        watch = self.watch
        current = watch.current if watch is not None else ""
        for part in sorted(self._worker_current, key=lambda p: p != "title"):
            compiling = self._worker_current[part]
            current = current or (compiling[-1] if compiling else "")
        doing = f"compiling {current}" if current else "loading the physics kernels"
        return self._shown, doing

    def status(self) -> str:
        """One line for a screen while it runs: what it does and how far it is."""
        share, doing = self.progress()
        return f"Preparing the physics: {doing} ({share:.0%})"


class LoadingState(State):
    name = "loading"

    def __init__(self, app: StateHost):
        super().__init__(app)
        self.tasks = [
            ("physics kernels", self._warm_physics, "kernels"),
            ("characters", self.app.load_roster, "content"),
            ("sounds", self.app.audio.load, "content"),
        ]
        if not self.app.headless:  # a window: the kernels load behind the screens (Warmup)
            self.tasks = self.tasks[1:]
        self.done = 0

    def _warm_physics(self) -> None:
        """Headless: only the title's kernels, on the main thread; the match's load where its
        first match steps (same results, frame for frame: only that step's wall time
        differs)."""
        self.app.physics_source = warm_title_kernels(self.app.settings["physics.preset"])

    def update(self, controls, system) -> None:
        super().update(controls, system)
        if not self.app.headless and getattr(self.app, "warmup", None) is None:
            # once the window is open (its GL set-up needs the CPU to itself: on 2 cores a
            # thread started before it cost the title 0.3 s), behind the content and frames
            self.app.warmup = Warmup(self.app.settings["physics.preset"]).start()
            from game.match.session import PHYSICS_SOURCE

            self.app.physics_source = PHYSICS_SOURCE
        if self.done < len(self.tasks):
            _, task, part = self.tasks[self.done]
            task()
            self.app.mark_startup(part)
            self.done += 1
            return
        self.app.after_loading()

    def view(self) -> Frame:
        label = self.tasks[self.done][0] if self.done < len(self.tasks) else "ready"
        return Frame(scene="loading", menu=MenuView(
            title="Shootout", subtitle=f"Loading {label}...",
            progress=self.done / len(self.tasks)))
