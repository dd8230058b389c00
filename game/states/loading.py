"""The first screen: a progress bar while numba compiles (or loads from its cache) the kernels.

A window loads only the kernels the title menu needs here (warm_title_kernels) and the
match's on a background thread while the menu runs (start_match_kernels): a cold first start
reaches the menu after about half of the compiling (issue 19). Headless runs load the title's
here too, on the main thread, and the match's where their first match steps.

Headless runs do one task per fixed step, so they stay deterministic frame for frame. A window
compiles the kernels on a worker thread while the main thread keeps drawing this screen: the
bar then moves with each kernel numba has compiled or loaded (`kernel_progress`), not only
between tasks. The time from start to the menu is measured (`App.startup_s`, split by part in
`App.startup_split`), reported in the headless summary, not asserted anywhere.
"""

from __future__ import annotations

import logging
import sys
import threading
from typing import TYPE_CHECKING

from game.frame import Frame, MenuView
from game.states.base import State

if TYPE_CHECKING:
    from game.states.host import StateHost

PHYSICS_PACKAGE = "game.physics"


def kernel_progress() -> tuple[int, int]:
    """(compiled, total) numba kernels of game.physics imported so far.

    A kernel counts once it has a compiled signature (compiled now or loaded from the cache);
    kernels inlined into their callers are never compiled on their own and are not counted.
    Read by duck type (a dispatcher has `signatures` and `py_func`) so no numba import is
    needed here.
    """
    compiled = total = 0
    for name, module in list(sys.modules.items()):
        if module is None or not (name == PHYSICS_PACKAGE
                                  or name.startswith(PHYSICS_PACKAGE + ".")):
            continue
        for value in list(vars(module).values()):
            if not (hasattr(value, "signatures") and hasattr(value, "py_func")):
                continue
            if value.py_func.__module__ != name:
                continue  # imported from another module: counted there
            if getattr(value, "targetoptions", {}).get("inline") == "always":
                continue
            total += 1
            compiled += bool(value.signatures)
    return compiled, total


def warm_title_kernels(preset: str) -> str:
    """Compile (or load) the kernels the title menu's backdrop steps: its scene's world,
    stepped twice (a flag: 11 of the 20 kernels a match needs, about half the cold compile
    time). Returns the physics' source name."""
    from game.match.world import physics
    from game.states.backdrop import Backdrop

    backdrop = Backdrop("menu", preset=preset)
    for _ in range(2):
        backdrop.step()
    return physics().source


def warm_match_kernels(preset: str) -> str:
    """Build a match world and kick once: every kernel a match calls compiles (or loads)
    now, not mid-kick. Returns the physics' source name."""
    from game.match.kick import KickSetup
    from game.match.session import default_keeper, make_world
    from game.match.world import physics

    api = physics()
    world = make_world(KickSetup(index=0, kicker=0, seed=0, keeper=default_keeper(),
                                 preset=preset))
    world.reset()
    world.kick(api.Shot(speed=25.0, aim_x=1.0, aim_y=1.0, spin=(0.0, 5.0, 0.0)))
    world.keeper_dive("left")
    for _ in range(3):
        world.step()
    return api.source


def start_match_kernels(app: StateHost) -> threading.Thread:
    """A window's match kernels, on a background thread while the menu runs
    (`app.kernel_thread`). numba compiles under one lock, so a match that starts before they
    are ready waits inside its first step for them, and never runs half-compiled code; a
    failure here is said once and shows again where the match calls the kernel."""
    preset = app.settings["physics.preset"]

    def run() -> None:
        try:
            warm_match_kernels(preset)
        except Exception as exc:  # the match will raise it on the main thread
            logging.getLogger(__name__).warning(
                "loading the match's physics kernels failed: %s", exc)

    thread = threading.Thread(target=run, name="shootout-match-kernels", daemon=True)
    thread.start()
    app.kernel_thread = thread
    return thread


class LoadingState(State):
    name = "loading"

    def __init__(self, app: StateHost):
        super().__init__(app)
        self.tasks = [
            ("physics kernels", self._warm_physics, "kernels"),
            ("characters", self.app.load_roster, "content"),
            ("sounds", self.app.audio.load, "sounds"),
        ]
        self.done = 0
        self._worker: threading.Thread | None = None
        self._worker_error: BaseException | None = None
        self._partial = 0.0  # how far the task under way is (0..1), for the bar

    def _warm_physics(self) -> None:
        """Only the title's kernels (warm_title_kernels). A window loads the match's on a
        background thread once the menu is up (start_match_kernels); a headless run loads
        them where its first match steps (same results, frame for frame: only the wall time
        of that step differs)."""
        self.app.physics_source = warm_title_kernels(self.app.settings["physics.preset"])

    def _run_in_worker(self) -> None:
        try:
            self._warm_physics()
        except BaseException as exc:  # handed to the main thread, raised there
            self._worker_error = exc

    def _step_worker(self) -> bool:
        """A window's kernels: start the worker, then report whether it has finished."""
        if self._worker is None:
            self._worker = threading.Thread(target=self._run_in_worker, name="shootout-kernels",
                                            daemon=True)
            self._worker.start()
        if self._worker.is_alive():
            compiled, total = kernel_progress()
            self._partial = min(compiled / total, 0.99) if total else 0.0
            return False
        self._worker.join()
        self._partial = 0.0
        if self._worker_error is not None:
            raise self._worker_error
        return True

    def update(self, controls, system) -> None:
        super().update(controls, system)
        if self.done < len(self.tasks):
            _, task, part = self.tasks[self.done]
            if part == "kernels" and not self.app.headless:
                if not self._step_worker():
                    return
            else:
                task()
            self.app.mark_startup(part)
            self.done += 1
            return
        if not self.app.headless:
            start_match_kernels(self.app)
        self.app.after_loading()

    def view(self) -> Frame:
        label = self.tasks[self.done][0] if self.done < len(self.tasks) else "ready"
        return Frame(scene="loading", menu=MenuView(
            title="Shootout", subtitle=f"Loading {label}...",
            progress=(self.done + self._partial) / len(self.tasks)))
