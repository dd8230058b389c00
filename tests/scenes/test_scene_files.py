"""A modder's scene files: the shipped ones are clean, a broken one is named by file and line
and falls back, and the game still gets a usable declaration for every screen."""

from __future__ import annotations

from pathlib import Path

import pytest

from game.content.fields import shown_path
from game.scene_files import FALLBACK, SCENE_NAMES, SCENES_DIR, check_scene_file, load_scenes

MATCH = """format: 1
effects:
  net: true
  flags: 2
  wind:
    mode: steady
  ball: true
  keeper: true
"""


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / f"{name}.yaml"
    path.write_text(text)
    return path


def test_every_screen_ships_a_clean_scene_file():
    scenes = load_scenes()
    assert scenes.problems == []
    assert set(scenes.effects) == set(SCENE_NAMES)
    menu, match = scenes.get("menu"), scenes.get("match")
    assert (menu.net, menu.flags, menu.ball, menu.keeper) == (False, 1, False, False)
    assert menu.wind.mode == "gusting" and menu.wind.gust == 0.5
    assert (match.net, match.flags, match.ball, match.keeper) == (True, 2, True, True)
    for name in ("settings", "pause", "loading"):
        assert not scenes.get(name).has_physics


@pytest.mark.parametrize("line,text,expected", [
    (3, "format: 1\neffects:\n  flags: 3\n",
     "effects.flags: 3 is not allowed; expected a whole number from 0 to 2"),
    (3, "format: 1\neffects:\n  nett: true\n", "did you mean 'net'?"),
    (3, "format: 1\neffects:\n  net: 'maybe'\n", "'maybe' is not allowed; expected true or false"),
    (4, "format: 1\neffects:\n  wind:\n    mode: storm\n",
     "effects.wind.mode: 'storm' is not allowed; expected one of: off, steady, gusting"),
    (5, "format: 1\neffects:\n  wind:\n    mode: gusting\n    gust: 0\n",
     "effects.wind.gust: a gusting wind needs a gust above 0"),
    (4, "format: 1\neffects:\n  wind:\n    velocity: [1, 2]\n", "effects.wind.velocity"),
    (2, "format: 1\nsleeping: 1\n", "sleeping: 1 is not allowed; expected true or false"),
    (1, "format: 2\neffects: {}\n", "format: 2 is not allowed"),
    (3, "format: 1\neffects:\n  crowd: !!python/object:os.system x\n", "is not allowed here"),
])
def test_a_broken_scene_file_is_named_by_file_line_and_field(tmp_path, line, text, expected):
    path = write(tmp_path, "menu", text)
    scene, problems = check_scene_file(path)
    assert scene is None
    messages = [str(p) for p in problems]
    where = f"{shown_path(path)}:{line}:"
    assert any(m.startswith(where) and expected in m for m in messages), messages


def test_a_broken_scene_falls_back_and_the_others_still_load(tmp_path):
    write(tmp_path, "match", "format: 1\neffects:\n  flags: many\n")
    write(tmp_path, "menu", "format: 1\neffects:\n  flags: 1\n")
    write(tmp_path, "lobby", "format: 1\neffects: {}\n")
    scenes = load_scenes(tmp_path)
    assert scenes.get("menu").flags == 1
    assert scenes.get("match") == FALLBACK["match"]  # the match keeps everything it needs
    assert scenes.get("results").has_physics is False  # missing: nothing is simulated
    text = "\n".join(scenes.problems)
    assert "match.yaml:3: effects.flags: 'many' is not allowed" in text
    assert "match.yaml: scene skipped, its built-in fallback is used" in text
    assert "lobby.yaml:1: no screen is called 'lobby'" in text
    assert "replay.yaml: missing" in text


def test_a_replay_must_simulate_what_the_match_does(tmp_path):
    write(tmp_path, "match", MATCH)
    write(tmp_path, "replay", MATCH.replace("keeper: true", "keeper: false"))
    scenes = load_scenes(tmp_path)
    assert scenes.get("replay").keeper is True  # the match's value wins
    assert any("replay.yaml:8: effects.keeper: must be True" in p for p in scenes.problems)


def test_the_shipped_folder_is_the_one_the_game_reads():
    assert SCENES_DIR.name == "scenes" and (SCENES_DIR / "match.yaml").is_file()


def test_physics_declared_for_a_screen_that_runs_none_is_reported_and_ignored(tmp_path):
    write(tmp_path, "pause", "format: 1\neffects:\n  net: true\n  crowd: idle\n")
    scenes = load_scenes(tmp_path)
    pause = scenes.get("pause")
    assert not pause.has_physics and pause.crowd == "idle"
    assert any("pause.yaml:2: effects: the pause screen runs no physics world" in p
               for p in scenes.problems)
