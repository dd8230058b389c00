"""config.yaml and the settings declarations: a bad value is named, reported and replaced."""

from pathlib import Path

import yaml

from game import settings as S


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "config.yaml"
    path.write_text(text)
    return path


def test_shipped_config_matches_the_declarations():
    assert S.DEFAULT_CONFIG.read_text() == S.render_config_yaml()
    values, messages = S.load_settings()
    assert messages == []
    assert dict(values) == dict(S.defaults())


def test_shipped_config_is_plain_yaml_with_every_key():
    tree = yaml.safe_load(S.DEFAULT_CONFIG.read_text())
    assert set(S.flatten(tree)) == set(S.BY_KEY)


def test_wrong_choice_names_key_and_allowed_values(tmp_path):
    values, messages = S.load_settings(write(tmp_path, "physics:\n  preset: ultra\n"))
    assert values["physics.preset"] == "medium"
    assert len(messages) == 1
    assert "physics.preset" in messages[0]
    assert "one of low, medium, high" in messages[0]


def test_out_of_range_number_falls_back_to_default(tmp_path):
    values, messages = S.load_settings(write(tmp_path, "window:\n  width: 50\n  height: 600\n"))
    assert values["window.width"] == 1280
    assert values["window.height"] == 600
    assert "window.width" in messages[0] and "320 to 7680" in messages[0]


def test_bool_is_not_accepted_as_a_number(tmp_path):
    values, messages = S.load_settings(write(tmp_path, "audio:\n  master_volume: true\n"))
    assert values["audio.master_volume"] == 0.8
    assert "audio.master_volume" in messages[0]


def test_unknown_key_is_reported_and_ignored(tmp_path):
    values, messages = S.load_settings(write(tmp_path, "window:\n  colour: red\n"))
    assert "window.colour" in messages[0] and "unknown" in messages[0]
    assert dict(values) == dict(S.defaults())


def test_unknown_key_name_is_rejected(tmp_path):
    values, messages = S.load_settings(
        write(tmp_path, "controls:\n  player1:\n    shoot: hyperspace\n"))
    assert values["controls.player1.shoot"] == "left shift"
    assert "controls.player1.shoot" in messages[0]


def test_duplicate_binding_restores_default_bindings(tmp_path):
    values, messages = S.load_settings(
        write(tmp_path, "controls:\n  player2:\n    shoot: w\n"))
    assert values["controls.player2.shoot"] == "right shift"
    assert any("bound twice" in m and "controls.player2.shoot" in m for m in messages)


def test_syntax_error_names_the_line(tmp_path):
    values, messages = S.load_settings(write(tmp_path, "window:\n  width: [1280\n"))
    assert dict(values) == dict(S.defaults())
    assert f"{tmp_path / 'config.yaml'}:" in messages[0] and "YAML syntax error" in messages[0]


def test_missing_file_starts_on_defaults(tmp_path):
    values, messages = S.load_settings(tmp_path / "nope.yaml")
    assert dict(values) == dict(S.defaults())
    assert "not found" in messages[0]


def test_later_layer_wins(tmp_path):
    base = write(tmp_path, "window:\n  width: 800\n")
    user = tmp_path / "user.yaml"
    user.write_text("window:\n  width: 1024\n")
    values, messages = S.load_settings(base, user)
    assert values["window.width"] == 1024 and messages == []


def test_default_bindings_do_not_overlap():
    codes = [S.key_code(s.default) for s in S.DECLARATIONS if s.kind == "key"]
    assert None not in codes
    assert len(set(codes)) == len(codes) == 2 * len(S.ACTIONS)
