"""Screens driven in-process: pause as a layer, the settings screen, fair play in the frames."""

import yaml

from game.match.session import Side
from game.settings import DECLARATIONS
from game.states.match import MatchState
from game.states.menu import TitleMenu
from game.states.settings_menu import SettingsMenu

from .helpers import key, make_app, run_frames, tap


def test_pause_is_a_layer_that_stops_the_match(tmp_path):
    app = make_app(tmp_path)
    app.push(TitleMenu(app))
    match = MatchState(app, (Side("A"), Side("B")), seed=1)
    app.push(match)
    run_frames(app, 5)
    steps = match.session.kick.steps
    tap(app, "escape")
    assert app.top.name == "pause" and app.stack[-2] is match
    run_frames(app, 30)
    assert match.session.kick.steps == steps  # nothing moves under the pause layer
    frame = app.renderer.last
    assert frame.scene == "match" and frame.overlay.title == "Paused"
    tap(app, "escape")
    assert app.top is match
    run_frames(app, 3)
    assert match.session.kick.steps == steps + 3
    assert app.renderer.frames == app.frames


def first_row(kind_key: str) -> int:
    return next(i for i, s in enumerate(DECLARATIONS) if s.key == kind_key)


def open_settings(app, row: str) -> SettingsMenu:
    menu = SettingsMenu(app)
    app.push(TitleMenu(app))
    app.push(menu)
    menu.selected = first_row(row)
    return menu


def test_remapping_refuses_a_key_that_is_already_bound(tmp_path):
    app = make_app(tmp_path)
    menu = open_settings(app, "controls.player2.shoot")
    tap(app, "return")
    assert menu.waiting_for_key == "controls.player2.shoot"
    tap(app, "w")  # player 1's up
    assert menu.waiting_for_key is not None
    assert "W is already bound to Player 1 - move up" in menu.message
    tap(app, "space")
    assert menu.waiting_for_key is None and menu.values["controls.player2.shoot"] == "space"
    tap(app, "escape")  # save and back
    assert app.top.name == "menu"
    saved = yaml.safe_load((tmp_path / "user.yaml").read_text())
    assert saved == {"controls": {"player2": {"shoot": "space"}}}
    assert app.settings["controls.player2.shoot"] == "space"
    assert app.input.keymap[key("space").key] == (1, "shoot")  # in use at once


def test_left_and_right_change_a_volume_within_its_range(tmp_path):
    app = make_app(tmp_path)
    menu = open_settings(app, "audio.master_volume")
    for _ in range(30):
        tap(app, "d")  # player 1 right
    assert menu.values["audio.master_volume"] == 1.0
    tap(app, "a")
    assert menu.values["audio.master_volume"] == 0.95


def test_the_keeper_sees_nothing_of_the_aim_before_the_strike(tmp_path):
    """Two kicks from the same seed, one aimed hard left, one hard right: every frame drawn
    before the ball is struck is the same in all that the screen shows."""
    shown = []
    for aim_key in ("a", "d"):
        app = make_app(tmp_path)
        app.push(TitleMenu(app))
        match = MatchState(app, (Side("A"), Side("B")), seed=4)
        app.push(match)
        frames = []
        events = {2: [key(aim_key), key("q")], 40: [key("left shift")], 41: [
            key("left shift", down=False)], 70: [key("left shift")]}
        for i in range(200):
            run_frames(app, 1, {0: events.get(i, [])})
            if match.session.kick.struck:
                break
            f = app.renderer.last
            frames.append((f.hud, f.kicker, f.ball.position.tolist(),
                           f.keepers[0].capsules.tolist(), f.camera))
        shown.append((frames, match.session.kick.shot))
    (left, left_shot), (right, right_shot) = shown
    assert left_shot.aim_x < -1.0 and right_shot.aim_x > 1.0  # the aims really differed
    assert len(left) == len(right) > 60
    assert left == right


def test_f3_puts_debug_numbers_in_the_match_frame(tmp_path):
    app = make_app(tmp_path)
    app.push(TitleMenu(app))
    app.push(MatchState(app, (Side("A"), Side("B")), seed=1))
    run_frames(app, 2)
    assert app.renderer.last.debug is None
    tap(app, "f3")
    debug = app.renderer.last.debug
    assert debug["phase"] == "aim" and debug["frames"] == app.frames - 1
    assert debug["draw_calls"] == 0  # the null renderer draws nothing


def test_quitting_a_match_from_pause_goes_to_the_menu_and_is_summarised(tmp_path):
    app = make_app(tmp_path)
    app.push(TitleMenu(app))
    match = MatchState(app, (Side("A", cpu="hard"), Side("B", cpu="hard")), seed=1)
    app.push(match)
    while not match.session.results:
        run_frames(app, 1)
    while app.top is not match:  # the replay of the first kick
        run_frames(app, 1)
    tap(app, "escape")
    for _ in range(2):
        tap(app, "s")  # down to "Quit to menu"
    tap(app, "return")
    assert app.top.name == "menu" and len(app.stack) == 1
    assert app.summary("test")["matches"] == [
        {"score": list(match.session.rules.score), "winner": None, "winner_side": None,
         "kicks": 1, "abandoned": True}]
