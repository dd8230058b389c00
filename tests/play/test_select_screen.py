"""Character select, menus and settings as a player reads them: both cursors, each player's own
keys, the keepers' numbers and powers from their YAML, key hints from the bindings in force,
and settings rows in words."""

import pytest

from game.physics.keeper import RANGES
from game.settings import DECLARATIONS
from game.states.hints import either, key_label, setting_label
from game.states.menu import TitleMenu
from game.states.select import CharacterSelect
from game.states.settings_menu import SettingsMenu

from .helpers import make_app, run_frames, tap


def select_on(app, cpu=(None, None)) -> CharacterSelect:
    app.push(TitleMenu(app))
    select = CharacterSelect(app, cpu=cpu)
    app.push(select)
    return select


def players(app):
    return app.renderer.last.menu.players


def index_of(app, cid: str) -> int:
    return [p.id for p in app.roster].index(cid)


def test_each_player_moves_his_own_cursor_and_both_are_in_the_frame(tmp_path):
    app = make_app(tmp_path)
    select = select_on(app)
    n = len(app.roster)
    start = list(select.choice)
    tap(app, "d")  # player 1's right
    tap(app, "d")
    tap(app, "left")  # player 2's left
    p1, p2 = players(app)
    assert (p1.tag, p1.who, p1.cursor) == ("P1", "Player 1", (start[0] + 2) % n)
    assert (p2.tag, p2.who, p2.cursor) == ("P2", "Player 2", (start[1] - 1) % n)
    assert p1.character == app.roster[p1.cursor].id and p2.name == app.roster[p2.cursor].name
    assert app.renderer.last.menu.picks == (p1.character, p2.character)
    assert len(app.renderer.last.keepers) == 2  # a body in each panel


def test_each_player_locks_with_his_own_shoot_and_unlocks_with_his_special(tmp_path):
    app = make_app(tmp_path)
    select = select_on(app)
    tap(app, "right shift")  # player 2 locks
    assert [p.locked for p in players(app)] == [False, True]
    tap(app, "right")  # a locked cursor stays put
    assert players(app)[1].cursor == select.choice[1]
    tap(app, "right ctrl")
    assert [p.locked for p in players(app)] == [False, False]
    tap(app, "left shift")
    assert [p.locked for p in players(app)] == [True, False]


def test_a_cpu_side_shows_its_pick_locked_in(tmp_path):
    app = make_app(tmp_path)
    select = select_on(app, cpu=(None, "hard"))
    tap(app, "a")
    cpu = players(app)[1]
    assert cpu.who == "CPU hard" and cpu.locked and cpu.cursor == select.choice[1]
    assert cpu.name == app.roster[select.choice[1]].name
    assert cpu.hint == "the CPU picks its keeper"


def test_stat_bars_carry_the_yaml_numbers_scaled_to_the_keeper_ranges(tmp_path):
    app = make_app(tmp_path)
    select = select_on(app)
    select.choice[0] = index_of(app, "titan")
    tap(app, "f3")  # any frame
    titan = players(app)[0]
    stats = {s.label: s for s in titan.stats}
    assert list(stats) == ["Height", "Reach", "Speed", "Dive", "Reaction"]
    assert (stats["Height"].value, stats["Height"].text) == (2.04, "2.04 m")
    assert stats["Height"].fraction == pytest.approx((2.04 - 1.6) / (2.1 - 1.6))
    assert (stats["Reach"].text, stats["Speed"].text, stats["Dive"].text) == (
        "0.95 m", "3.6 m/s", "4.6 m/s")
    lo, hi = RANGES["reaction"]
    assert stats["Reaction"].text == "0.26 s"  # slower than most: a shorter bar
    assert stats["Reaction"].fraction == pytest.approx(1 - (0.26 - lo) / (hi - lo))
    assert titan.height == 2.04


def test_the_power_shows_its_name_description_and_limit_from_the_yaml(tmp_path):
    app = make_app(tmp_path)
    select = select_on(app)
    select.choice = [index_of(app, "titan"), index_of(app, "blitz")]
    tap(app, "f3")
    titan, blitz = players(app)
    assert titan.power == "Colossus" and titan.power_limit == "2 uses a match"
    assert titan.power_text == app.content.characters["titan"].power.description  # the YAML
    assert titan.description == app.content.characters["titan"].description
    assert blitz.power == "Afterburner" and blitz.power_limit == "25 s cooldown"


def test_select_hints_name_each_players_own_keys_and_follow_a_rebind(tmp_path):
    app = make_app(tmp_path)
    select_on(app)
    tap(app, "f3")
    p1, p2 = players(app)
    assert p1.hint == "A/D: choose   Left Shift: lock   Left Ctrl: unlock"
    assert p2.hint == "Left/Right: choose   Right Shift: lock   Right Ctrl: unlock"
    assert app.renderer.last.menu.hints == "Esc: back   F5: reload characters"
    values = dict(app.settings)
    values["controls.player1.shoot"] = "space"
    app.apply_settings(values)
    tap(app, "f3")
    assert players(app)[0].hint == "A/D: choose   Space: lock   Left Ctrl: unlock"


def test_menus_show_key_hints_built_from_the_bindings(tmp_path):
    app = make_app(tmp_path)
    menu = TitleMenu(app)
    app.push(menu)
    tap(app, "f3")
    assert app.renderer.last.menu.hints == (
        "W/S or Up/Down: choose   Shift or Enter: select   Esc: back")
    tap(app, "s")  # onto "Versus CPU": left/right picks the level
    assert "A/D or Left/Right: CPU level" in app.renderer.last.menu.hints
    values = dict(app.settings)
    values["controls.player1.up"] = "i"
    values["controls.player2.shoot"] = "space"
    app.apply_settings(values)
    tap(app, "f3")
    assert app.renderer.last.menu.hints == ("I/S or Up/Down: choose   A/D or Left/Right: CPU "
                                            "level   Left Shift or Space or Enter: select   "
                                            "Esc: back")


def test_settings_rows_read_as_words(tmp_path):
    app = make_app(tmp_path)
    app.push(TitleMenu(app))
    settings = SettingsMenu(app)
    app.push(settings)
    tap(app, "f3")
    rows = app.renderer.last.menu.items
    assert "Player 2 - move left: Left" in rows
    assert "Player 1 - shoot / dive: Left Shift" in rows
    assert "Player 2 - spin left: [" in rows
    assert "Player 2 - special power: Right Ctrl" in rows
    for setting, row in zip(DECLARATIONS, rows, strict=False):
        if setting.kind != "key":
            assert row.startswith(setting.help + ": ")  # its declaration's words
        assert "player1" not in row and "player2" not in row and "_" not in row
    assert "Esc: save and back" in app.renderer.last.menu.hints
    settings.selected = next(i for i, s in enumerate(DECLARATIONS) if s.kind == "key")
    tap(app, "f3")
    assert "Shift or Enter: rebind" in app.renderer.last.menu.hints


@pytest.mark.parametrize("name, label", [
    ("left shift", "Left Shift"), ("right ctrl", "Right Ctrl"), ("[", "["), ("return", "Enter"),
    ("escape", "Esc"), ("up", "Up"), ("w", "W"), ("f5", "F5"), ("keypad enter", "Keypad Enter")])
def test_key_names_read_as_a_keyboard_shows_them(name, label):
    assert key_label(name) == label


def test_keys_that_do_the_same_thing_read_once():
    assert either(["Left Shift", "Right Shift", "Enter"]) == "Shift or Enter"
    assert either(["Left Shift", "Space"]) == "Left Shift or Space"
    assert either(["W/S", "W/S"]) == "W/S"


def test_every_key_setting_has_words_for_its_player_and_action():
    labels = [setting_label(s) for s in DECLARATIONS if s.kind == "key"]
    assert len(set(labels)) == len(labels) == 16
    assert all(label.startswith(("Player 1 - ", "Player 2 - ")) for label in labels)


def test_the_pause_layer_says_esc_resumes(tmp_path):
    from game.match.session import Side
    from game.states.match import MatchState

    app = make_app(tmp_path)
    app.push(TitleMenu(app))
    app.push(MatchState(app, (Side("A"), Side("B")), seed=1))
    tap(app, "escape")
    assert app.renderer.last.overlay.hints == (
        "W/S or Up/Down: choose   Shift or Enter: select   Esc: resume")


def test_the_keepers_turn_slowly_in_their_ready_stance_and_keep_their_heights(tmp_path):
    """Both previews turn about the vertical through the pelvis at TURN_RATE (the same angle
    for both), their capsules turned with them; a turn changes nobody's height."""
    import numpy as np

    from game.states.select import TURN_RATE

    app = make_app(tmp_path)
    select_on(app)
    run_frames(app, 1)
    before = [np.array(b.capsules) for b in app.renderer.last.keepers]
    yaw0 = app.renderer.last.keepers[0].facing
    run_frames(app, 60)  # one second of fixed steps
    after = app.renderer.last.keepers
    assert [b.state for b in after] == ["stand", "stand"]  # physics' ready stance
    turned_by = after[0].facing - yaw0
    assert turned_by == pytest.approx(TURN_RATE * 1.0)
    assert after[1].facing == after[0].facing
    for old, body in zip(before, after, strict=True):
        new = np.asarray(body.capsules)
        assert new[:, [1, 4]].max() == pytest.approx(old[:, [1, 4]].max())  # same height
        assert np.abs(new[:, [0, 2]] - old[:, [0, 2]]).max() > 0.05  # the hands moved round
        hips = [i for i, n in enumerate(body.names) if n.startswith("leg")]
        assert np.allclose(new[hips, 0:3].mean(axis=0), old[hips, 0:3].mean(axis=0))
        radius = np.hypot(*(old[:, [0, 2]] - old[hips, 0:3].mean(axis=0)[[0, 2]]).T)
        assert np.allclose(np.hypot(*(new[:, [0, 2]] - new[hips, 0:3].mean(axis=0)[[0, 2]]).T),
                           radius)  # turned, not moved
