"""The seams between the states and the renderer: what the real screens put into their Frames
(flag textures, the select preview's keeper, F3's physics numbers) and how the window's F11 and
resizes reach the renderer. Dummy driver, NullRenderer."""

from __future__ import annotations

import numpy as np
import pygame

from game.input.actions import Controls
from game.match.session import Side
from tests.play.helpers import key, make_app, run_frames, tap


def match_state(app):
    from game.states.match import MatchState

    a, b = app.roster[0], app.roster[1]
    sides = (Side("A", a.id, dict(a.keeper), "hard", a.primary, a.secondary),
             Side("B", b.id, dict(b.keeper), "hard", b.primary, b.secondary))
    return MatchState(app, sides, picks=(a, b), seed=3), a, b


def test_the_match_flags_carry_each_keepers_flag_from_his_yaml(tmp_path):
    app = make_app(tmp_path)
    state, a, b = match_state(app)
    frame = state.view()
    flags = {c.name: c.texture for c in frame.cloths if c.name.startswith("flag")}
    assert flags == {"flag_left": f"textures/flag_{a.id}.png",
                     "flag_right": f"textures/flag_{b.id}.png"}
    assert a.character.flag.name == f"flag_{a.id}.png"  # what the YAML names


def test_a_keeper_without_a_flag_flies_the_default_one(tmp_path):
    from game.states.pitch import DEFAULT_FLAG, flag_textures

    app = make_app(tmp_path)
    first = app.roster[0]
    assert flag_textures(app.content, (first.id, "no_such_keeper")) == (
        f"textures/flag_{first.id}.png", DEFAULT_FLAG)
    assert flag_textures(None, ()) == (DEFAULT_FLAG, DEFAULT_FLAG)  # the menu: nobody yet


def test_select_hands_each_players_keeper_posed_by_physics_and_sized_from_his_numbers(
        tmp_path):
    from game.physics.keeper import PART_NAMES
    from game.states.select import CharacterSelect

    app = make_app(tmp_path)
    select = CharacterSelect(app, cpu=(None, None))
    heights = {}
    for _ in range(len(app.roster)):
        frame = select.view()
        pick = app.roster[select.choice[0]]
        body, _ = frame.keepers  # one per player, player 1's first
        assert body.names == PART_NAMES and body.primary == pick.primary
        assert body.capsules.shape == (len(PART_NAMES), 7)
        head = body.capsules[PART_NAMES.index("head")]
        heights[pick.id] = (head[1] + head[6], pick.keeper["height"])  # top of the head
        assert {c.name: c.texture for c in frame.cloths if c.name == "flag_left"} == {
            "flag_left": f"textures/flag_{pick.id}.png"}  # player 1's flag flies on the left
        select.update([Controls(pressed=frozenset({"right"})), Controls()], frozenset())
    for top, height in heights.values():
        assert abs(top - height) < 0.1 * height  # the figure is as tall as the YAML says
    tallest = max(heights, key=lambda c: heights[c][1])
    shortest = min(heights, key=lambda c: heights[c][1])
    assert heights[tallest][0] > heights[shortest][0]


def test_f3_puts_the_physics_numbers_into_a_real_match_frame(tmp_path):
    app = make_app(tmp_path)
    state, _, _ = match_state(app)
    app.push(state)
    idle = [Controls(), Controls()]
    for _ in range(5):
        state.update(idle, frozenset())
    assert state.view().debug is None  # F3 off: nothing to show
    app.debug = True
    debug = state.view().debug
    assert {"preset", "solver", "substeps", "iterations", "physics_ms", "physics_ms_mean",
            "max_strain"} <= set(debug)
    assert debug["preset"] == app.settings["physics.preset"]
    assert debug["solver"] in ("springs", "xpbd")
    assert debug["substeps"] >= 1 and debug["iterations"] >= 1
    assert 0.0 < debug["physics_ms"] < 1000.0 and 0.0 < debug["physics_ms_mean"] < 1000.0
    assert 1.0 <= debug["max_strain"] < 1.5  # hanging cloth: a few percent at most


def test_f3_in_the_kick_replay_shows_the_same_numbers(tmp_path):
    from game.states.replay import KickReplay

    app = make_app(tmp_path)
    state, _, _ = match_state(app)
    idle = [Controls(), Controls()]
    while state.session.step(idle) is None:
        pass
    replay = KickReplay(app, state.session.results[-1], state.sides)
    for _ in range(3):
        replay.show._advance()
    app.debug = True
    debug = replay.view().debug
    assert debug["substeps"] >= 1 and "max_strain" in debug and "preset" in debug


class FakeWindow:
    """game.render.window's two calls, for a run with no real window."""

    def __init__(self):
        self.toggles = 0
        self.sizes = []

    def toggle_fullscreen(self):
        self.toggles += 1
        return (1920, 1080) if self.toggles % 2 else (1280, 720)

    def set_window_size(self, w, h):
        self.sizes.append((w, h))
        return (w, h)


def test_f11_toggles_fullscreen_and_the_renderer_draws_at_the_new_size(tmp_path):
    from game.states.menu import TitleMenu

    app = make_app(tmp_path)
    app.window = FakeWindow()
    app.push(TitleMenu(app))
    tap(app, "f11")
    assert app.window.toggles == 1 and app.fullscreen
    assert (app.renderer.width, app.renderer.height) == (1920, 1080)
    tap(app, "f11")
    assert app.window.toggles == 2 and not app.fullscreen
    assert (app.renderer.width, app.renderer.height) == (1280, 720)


def test_a_resized_window_reaches_the_renderer_at_once(tmp_path):
    from game.states.menu import TitleMenu

    app = make_app(tmp_path)
    app.push(TitleMenu(app))
    run_frames(app, 1, {0: [pygame.event.Event(pygame.VIDEORESIZE, size=(800, 600), w=800,
                                               h=600)]})
    assert (app.renderer.width, app.renderer.height) == (800, 600)
    app.handle(pygame.event.Event(pygame.WINDOWSIZECHANGED, x=1024, y=576))
    assert (app.renderer.width, app.renderer.height) == (1024, 576)
    assert app.renderer.last.scene == "menu"  # and the menu went on drawing
    app.handle(key("f11"))  # headless: no window, nothing toggles, nothing breaks
    run_frames(app, 1)
    assert not app.fullscreen


def test_settings_apply_the_resolution_and_fullscreen_without_a_restart(tmp_path):
    app = make_app(tmp_path)
    app.window = FakeWindow()
    values = dict(app.settings)
    values["window.width"], values["window.height"] = 1600, 900
    app.apply_settings(values)
    assert app.window.sizes == [(1600, 900)]
    assert (app.renderer.width, app.renderer.height) == (1600, 900)
    values["window.fullscreen"] = True
    app.apply_settings(values)
    assert app.window.toggles == 1 and app.fullscreen
    assert np.array_equal((app.renderer.width, app.renderer.height), (1920, 1080))


def test_closing_the_window_quits_from_any_screen(tmp_path):
    from game.states.menu import TitleMenu

    app = make_app(tmp_path)
    app.push(TitleMenu(app))
    run_frames(app, 2)
    assert app.running
    frames = app.frames
    run_frames(app, 3, {0: [pygame.event.Event(pygame.QUIT)]})
    assert not app.running
    assert app.frames == frames  # nothing more is drawn once the window is closed
