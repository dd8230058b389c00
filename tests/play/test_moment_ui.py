"""The screens around the decisive moment, as a player meets them: the results stay until
Enter or shoot (after a guard time), any key at all skips an intro, the window's real size is
what gets drawn, and the settings screen's window size applies at once. Dummy driver."""

from __future__ import annotations

import pygame
import pytest

from game.input.actions import Controls
from tests.play.helpers import key, make_app, run_frames, tap

IDLE = [Controls(), Controls()]


def finished_results(app):
    from game.states.match import MatchState
    from game.states.menu import TitleMenu
    from game.states.results import ResultsState

    a, b = app.roster[0], app.roster[1]
    sides = (a.side("CPU A", "hard"), b.side("CPU B", "hard"))
    match = MatchState(app, sides, picks=(a, b), seed=5)
    app.keep_replays = False
    while not match.session.finished:
        if match.session.step(IDLE) is not None and not match.session.finished:
            match.session.next_kick()
    app.push(TitleMenu(app))
    results = ResultsState(app, match.session)
    app.push(results)
    return results


@pytest.mark.slow
def test_the_results_ignore_esc_and_p_and_leave_on_enter_only_after_the_guard(tmp_path):
    from game.states.results import GUARD_STEPS

    app = make_app(tmp_path)
    results = finished_results(app)
    for name in ("escape", "p", "return", "left shift"):  # too early, or not a way out
        tap(app, name)
        assert app.top is results, name
    run_frames(app, GUARD_STEPS)
    tap(app, "escape")
    tap(app, "p")
    assert app.top is results  # Esc and P never throw the result away
    tap(app, "return")
    assert app.top is not results and app.top.name == "menu"


@pytest.mark.slow
def test_shoot_leaves_the_results_after_the_guard(tmp_path):
    from game.states.results import GUARD_STEPS

    app = make_app(tmp_path)
    results = finished_results(app)
    run_frames(app, GUARD_STEPS + 1)
    assert app.top is results
    tap(app, app.settings.bindings("player2")["shoot"])
    assert app.top.name == "menu"


def test_a_key_bound_to_nothing_still_reaches_the_states_as_any_key(tmp_path):
    app = make_app(tmp_path)
    app.handle(key("x"))  # not a player's key, not a menu key
    _, system = app.input.take()
    assert system == frozenset({"any_key"})


class DrawableWindow:
    """A window whose drawable is not the size asked for (no window manager: F11 is ignored)."""

    def __init__(self, size):
        self.size = size
        self.asked = []

    def drawable_size(self):
        return self.size

    def toggle_fullscreen(self):
        self.asked.append("fullscreen")
        return (1920, 1080)  # what SDL believes; the X window did not change

    def set_window_size(self, w, h):
        self.asked.append((w, h))
        self.size = (w, h)
        return self.size


def test_f11_without_a_window_manager_draws_at_the_window_real_size(tmp_path):
    from game.states.menu import TitleMenu

    app = make_app(tmp_path)
    app.window = DrawableWindow((800, 600))
    app.renderer.resize(800, 600)
    app.push(TitleMenu(app))
    tap(app, "f11")
    assert app.window.asked == ["fullscreen"]
    assert (app.renderer.width, app.renderer.height) == (800, 600)  # the whole picture shows
    app.handle(pygame.event.Event(pygame.VIDEORESIZE, size=(1920, 1080), w=1920, h=1080))
    assert (app.renderer.width, app.renderer.height) == (800, 600)
    app.window.size = (1024, 576)  # the drawable really changed (a window manager did it)
    app.sync_window(now=100.0)
    assert (app.renderer.width, app.renderer.height) == (1024, 576)
    app.window.size = (640, 480)
    app.sync_window(now=100.1)  # read back a few times a second, not every frame
    assert (app.renderer.width, app.renderer.height) == (1024, 576)
    app.sync_window(now=100.3)
    assert (app.renderer.width, app.renderer.height) == (640, 480)


def test_the_settings_window_size_is_shown_as_soon_as_it_changes(tmp_path):
    app = make_app(tmp_path)
    app.window = DrawableWindow((1280, 720))
    values = dict(app.settings)
    values["window.width"], values["window.height"] = 800, 600
    app.preview_window(values)
    assert app.window.asked == [(800, 600)]
    assert (app.renderer.width, app.renderer.height) == (800, 600)


def test_changing_the_window_width_in_settings_resizes_the_window_before_leaving(tmp_path):
    from game.settings import DECLARATIONS
    from game.states.settings_menu import SettingsMenu

    app = make_app(tmp_path)
    app.window = DrawableWindow((1280, 720))
    menu = SettingsMenu(app)
    menu.selected = [s.key for s in DECLARATIONS].index("window.width")
    menu.on_side(-1)
    width = menu.values["window.width"]
    assert width != 1280 and app.window.asked == [(width, 720)]
    assert app.renderer.width == width  # drawn at the new size already, still on the screen
