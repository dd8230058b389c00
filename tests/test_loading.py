"""The loading screen: kernels counted as numba compiles them, a window's worker thread."""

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


def test_a_window_warms_the_kernels_on_a_worker_while_the_screen_keeps_drawing():
    app = _App(headless=False)
    state = loading.LoadingState(app)
    state.update([], frozenset())
    assert state._worker is not None and state.done in (0, 1)
    state._worker.join()
    while state.done < len(state.tasks):
        state.update([], frozenset())
    assert app.physics_source == "game.physics"
    assert app.parts == ["kernels", "content", "sounds"]
    assert app.loaded == ["characters", "sounds"]
    assert state.view().menu.progress == 1.0
    state.update([], frozenset())
    assert app.after == 1
    app.kernel_thread.join()  # the match's kernels, loaded while the menu ran
    from game.physics import driver

    assert driver.match_frame.signatures


def test_a_window_loads_the_titles_kernels_first_and_the_matchs_behind_the_menu(monkeypatch):
    calls: list[tuple[str, str]] = []
    monkeypatch.setattr(loading, "warm_title_kernels",
                        lambda preset: calls.append(("title", threading.current_thread().name))
                        or "game.physics")
    monkeypatch.setattr(loading, "warm_match_kernels",
                        lambda preset: calls.append(("match", threading.current_thread().name))
                        or "game.physics")
    app = _App(headless=False)
    state = loading.LoadingState(app)
    state.update([], frozenset())
    state._worker.join()
    assert calls == [("title", "shootout-kernels")]  # the menu's only, before the menu
    while app.after == 0:
        state.update([], frozenset())
    app.kernel_thread.join()
    assert calls[1] == ("match", "shootout-match-kernels")  # the rest behind the menu
    assert app.physics_source == "game.physics"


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
    assert calls == ["MainThread"] and not hasattr(app, "kernel_thread")
    assert app.physics_source == "game.physics"


def test_headless_runs_load_on_the_main_thread_one_task_a_step():
    app = _App(headless=True)
    state = loading.LoadingState(app)
    state.update([], frozenset())
    assert state._worker is None and state.done == 1 and app.parts == ["kernels"]
    assert state.view().menu.progress == pytest.approx(1 / 3)


def test_a_failure_on_the_worker_is_raised_on_the_main_thread():
    app = _App(headless=False)
    state = loading.LoadingState(app)

    release = threading.Event()

    def broken() -> None:
        release.wait()
        raise RuntimeError("kernel went wrong")

    state._warm_physics = broken
    state.update([], frozenset())  # the worker waits: this step only starts it
    assert state.done == 0 and state._worker.is_alive()
    release.set()
    state._worker.join()
    with pytest.raises(RuntimeError, match="kernel went wrong"):
        state.update([], frozenset())
    assert state.done == 0 and app.parts == []
