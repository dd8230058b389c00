"""The loading screen and the kernels behind it: counted as numba compiles them, a window's
Warmup thread (the title's backdrop first, then the match's), its progress, and the title
menu that opens without waiting for it."""

from __future__ import annotations

import threading

import pytest

from game.states import loading


class _App:
    """What LoadingState uses of the App, and a record of what it was told."""

    def __init__(self, headless: bool) -> None:
        self.headless = headless
        self.settings = {"physics.preset": "medium"}
        self.physics_source = ""
        self.parts: list[str] = []
        self.loaded: list[str] = []
        self.audio = type("Audio", (), {"load": lambda _: self.loaded.append("sounds")})()
        self.after = 0

    def load_roster(self) -> None:
        self.loaded.append("characters")

    def mark_startup(self, part: str) -> None:
        self.parts.append(part)

    def after_loading(self) -> None:
        self.after += 1


def test_kernel_progress_counts_a_kernel_once_numba_has_compiled_it():
    from game.physics import kernels

    compiled, total = loading.kernel_progress()
    assert 0 <= compiled <= total and total > 5
    import numpy as np

    kernels.all_finite(np.zeros((4, 3)), np.zeros((4, 3)))  # compiled now or loaded from the cache
    after, total_after = loading.kernel_progress()
    assert total_after == total and kernels.all_finite.signatures
    assert after >= max(compiled, 1)


def _until_done(warmup: loading.Warmup) -> list[float]:
    """The progress the title would show, read until the thread ends (and once after)."""
    seen = []
    while warmup.thread.is_alive():
        seen.append(warmup.progress()[0])
        warmup.thread.join(0.01)
    seen.append(warmup.progress()[0])
    return seen


def test_a_window_opens_the_title_without_waiting_for_any_kernel(monkeypatch):
    release = threading.Event()
    calls: list[tuple[str, str]] = []

    def title(preset):
        release.wait()  # still compiling when the title opens
        calls.append(("title", threading.current_thread().name))
        return "backdrop"

    monkeypatch.setattr(loading, "title_backdrop", title)
    monkeypatch.setattr(loading, "warm_match_kernels",
                        lambda preset: calls.append(("match", threading.current_thread().name))
                        or "game.physics")
    app = _App(headless=False)
    state = loading.LoadingState(app)
    while app.after == 0:
        state.update([], frozenset())
    assert app.loaded == ["characters", "sounds"] and app.parts == ["content", "content"]
    warmup = app.warmup
    assert not warmup.title_ready and warmup.take_title_backdrop() is None and calls == []
    assert app.physics_source == "game.physics"
    release.set()
    warmup.thread.join()
    assert calls == [("title", "shootout-kernels"), ("match", "shootout-kernels")]
    assert warmup.title_ready and warmup.done and warmup.error is None
    assert warmup.take_title_backdrop() == "backdrop"
    assert warmup.take_title_backdrop() is None  # only once: a later title builds its own


def test_the_progress_never_goes_back_and_reaches_one():
    warmup = loading.Warmup("medium").start()
    seen = _until_done(warmup)
    assert all(b >= a for a, b in zip(seen, seen[1:], strict=False))
    assert seen[-1] == 1.0 and all(0.0 <= s <= 1.0 for s in seen)
    assert warmup.progress() == (1.0, "ready")
    from game.physics import driver

    assert driver.match_frame.signatures  # the match's kernels are in too


def test_the_progress_holds_its_highest_value_when_more_kernels_are_imported(monkeypatch):
    warmup = loading.Warmup("medium")  # not started: progress read from kernel_progress alone
    counts = iter([(5, 10), (5, 20), (12, 20)])  # a module with ten more kernels came in
    monkeypatch.setattr(loading, "kernel_progress", lambda: next(counts))
    assert [warmup.progress()[0] for _ in range(3)] == [0.5, 0.5, 0.6]


def test_the_progress_names_the_kernel_numba_is_compiling():
    warmup = loading.Warmup("medium")
    watch = loading.CompileWatch()
    warmup.watch = watch
    watch.compiling = ["cloth_frame", "vertex_normals"]
    assert warmup.progress()[1] == "compiling vertex_normals"
    assert "compiling vertex_normals" in warmup.status()
    watch.compiling = []
    assert warmup.progress()[1] == "loading the physics kernels"


def test_the_compile_watch_counts_only_the_physics_kernels():
    class Func:
        def __init__(self, module, name):
            self.__module__, self.__name__ = module, name

    def event(module, name):
        return type("Event", (), {"data": {"dispatcher": type("D", (), {
            "py_func": Func(module, name)})()}})()

    watch = loading.CompileWatch()
    watch.on_start(event("game.physics.kernels", "cloth_frame"))
    watch.on_start(event("numba.cpython.unicode", "join"))  # numba's own helper: not counted
    assert watch.current == "cloth_frame"
    watch.on_end(event("numba.cpython.unicode", "join"))
    watch.on_end(event("game.physics.kernels", "cloth_frame"))
    assert watch.compiled == 1 and watch.current == "" and set(watch.seconds) == {"cloth_frame"}


def test_a_failure_on_the_thread_is_said_and_lets_the_screens_go_on(monkeypatch, caplog):
    def broken(preset):
        raise RuntimeError("kernel went wrong")

    monkeypatch.setattr(loading, "title_backdrop", broken)
    warmup = loading.Warmup("medium").start()
    warmup.thread.join()
    assert isinstance(warmup.error, RuntimeError) and warmup.done and warmup.title_ready
    assert warmup.take_title_backdrop() is None  # the title builds its own: the error shows there
    assert "kernel went wrong" in caplog.text


def test_headless_loads_the_titles_kernels_on_the_main_thread_and_no_thread(monkeypatch):
    calls: list[str] = []
    monkeypatch.setattr(loading, "warm_title_kernels",
                        lambda preset: calls.append(threading.current_thread().name)
                        or "game.physics")
    monkeypatch.setattr(loading, "warm_match_kernels", lambda preset: calls.append("match"))
    app = _App(headless=True)
    state = loading.LoadingState(app)
    while app.after == 0:
        state.update([], frozenset())
    assert calls == ["MainThread"] and not hasattr(app, "warmup")
    assert app.physics_source == "game.physics"
    assert app.parts == ["kernels", "content", "content"]


def test_headless_runs_load_on_the_main_thread_one_task_a_step():
    app = _App(headless=True)
    state = loading.LoadingState(app)
    state.update([], frozenset())
    assert state.done == 1 and app.parts == ["kernels"]
    assert state.view().menu.progress == pytest.approx(1 / 3)


def test_the_title_menus_modules_import_no_numba():
    """The title's screens import the light part of game.physics only: numba, and the kernels,
    load on the Warmup thread (issue 19)."""
    import subprocess
    import sys
    from pathlib import Path

    code = ("import sys; import game.states.menu, game.states.loading, game.states.backdrop, "
            "game.scene_files, game.app; print(sorted(m for m in ('numba', 'game.physics.kernels', "
            "'game.physics.world') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], cwd=Path(__file__).resolve().parents[1],
                         capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]"


def test_the_compile_watch_parts_a_compile_from_its_callees():
    class Func:
        def __init__(self, name):
            self.__module__, self.__name__ = "game.physics.kernels", name

    def event(name):
        return type("Event", (), {"data": {"dispatcher": type("D", (), {
            "py_func": Func(name)})()}})()

    clock = iter([0.0, 1.0, 4.0, 10.0, 20.0, 22.0])
    watch = loading.CompileWatch()
    watch.clock = lambda: next(clock)
    watch.on_start(event("cloth_frame"))
    watch.on_start(event("vertex_normals"))  # typing cloth_frame compiles its callee
    watch.on_end(event("vertex_normals"))
    watch.on_end(event("cloth_frame"))
    watch.on_start(event("vertex_normals"))  # a second signature of it
    watch.on_end(event("vertex_normals"))
    assert watch.seconds == {"cloth_frame": 10.0, "vertex_normals": 5.0}
    assert watch.own_seconds == {"cloth_frame": 7.0, "vertex_normals": 5.0}
    assert watch.signatures == {"cloth_frame": 1, "vertex_normals": 2}
