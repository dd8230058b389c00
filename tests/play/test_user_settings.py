"""The player's own settings file: merged over config.yaml, saved atomically, never lost."""

import yaml

from game import settings as S


def test_only_changes_are_saved_and_read_back(tmp_path):
    user = tmp_path / "shootout" / "settings.yaml"
    settings, base, messages = S.load_all(None, user)
    assert messages == [] and dict(settings) == dict(base)
    changed = settings.replace(audio__master_volume=0.3, controls__player1__shoot="space")
    S.save_user_settings(changed, base, user)
    assert yaml.safe_load(user.read_text()) == {
        "audio": {"master_volume": 0.3}, "controls": {"player1": {"shoot": "space"}}}
    assert [p.name for p in user.parent.iterdir()] == ["settings.yaml"]  # no temp file left
    again, _, messages = S.load_all(None, user)
    assert messages == [] and again["audio.master_volume"] == 0.3
    assert again["controls.player1.shoot"] == "space"


def test_a_broken_file_is_reported_backed_up_and_replaced(tmp_path):
    user = tmp_path / "settings.yaml"
    broken = "audio:\n  master_volume: [0.3\n"
    user.write_text(broken)
    settings, base, messages = S.load_all(None, user)
    assert dict(settings) == dict(base)
    assert len(messages) == 1 and str(user) in messages[0] and "YAML syntax error" in messages[0]
    backups = list(tmp_path.glob("settings.yaml.broken-*"))
    assert len(backups) == 1 and backups[0].read_text() == broken  # nothing the player wrote lost
    assert backups[0].name in messages[0]
    assert yaml.safe_load(user.read_text()) is None  # replaced by the defaults (comments only)
    _, _, messages = S.load_all(None, user)
    assert messages == []  # the next start is clean


def test_a_file_that_is_not_a_mapping_counts_as_broken(tmp_path):
    user = tmp_path / "settings.yaml"
    user.write_text("- just\n- a list\n")
    _, _, messages = S.load_all(None, user)
    assert "expected a mapping" in messages[0]
    assert list(tmp_path.glob("settings.yaml.broken-*"))


def test_one_bad_value_falls_back_alone(tmp_path):
    user = tmp_path / "settings.yaml"
    user.write_text("audio:\n  master_volume: 7\n  crowd_volume: 0.1\n")
    settings, _, messages = S.load_all(None, user)
    assert settings["audio.master_volume"] == 0.8 and settings["audio.crowd_volume"] == 0.1
    assert len(messages) == 1 and "audio.master_volume" in messages[0]
    assert str(user) in messages[0]
    assert not list(tmp_path.glob("*.broken-*"))


def test_a_save_that_fails_leaves_the_old_file(tmp_path, monkeypatch):
    user = tmp_path / "settings.yaml"
    user.write_text("audio:\n  master_volume: 0.5\n")
    settings, base, _ = S.load_all(None, user)

    def boom(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(S.os, "replace", boom)
    try:
        S.save_user_settings(settings.replace(audio__master_volume=0.1), base, user)
    except OSError:
        pass
    assert user.read_text() == "audio:\n  master_volume: 0.5\n"
    assert [p.name for p in tmp_path.iterdir()] == ["settings.yaml"]


def test_a_file_that_is_not_utf8_counts_as_broken(tmp_path):
    user = tmp_path / "settings.yaml"
    broken = b"audio:\n  master_volume: 0.3 \xe9\n"
    user.write_bytes(broken)
    settings, base, messages = S.load_all(None, user)
    assert dict(settings) == dict(base)
    assert len(messages) == 1 and str(user) in messages[0] and "not UTF-8" in messages[0]
    backups = list(tmp_path.glob("settings.yaml.broken-*"))
    assert len(backups) == 1 and backups[0].read_bytes() == broken  # kept byte for byte


def test_a_clash_in_config_yaml_is_reported_once(tmp_path):
    config = tmp_path / "config.yaml"
    config.write_text("controls:\n  player1:\n    up: s\n")
    user = tmp_path / "settings.yaml"
    user.write_text("audio:\n  master_volume: 0.5\n")
    settings, _, messages = S.load_all(config, user)
    assert len(messages) == 1 and "bound twice" in messages[0]
    assert settings["controls.player1.up"] == "w" and settings["audio.master_volume"] == 0.5


def test_a_backed_up_file_is_said_to_be_kept_even_if_no_fresh_one_can_be_written(tmp_path,
                                                                                  monkeypatch):
    user = tmp_path / "settings.yaml"
    user.write_text("audio: [\n")

    def full_disk(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(S, "atomic_write_text", full_disk)
    settings, base, messages = S.load_all(None, user)
    assert dict(settings) == dict(base)
    backups = list(tmp_path.glob("settings.yaml.broken-*"))
    assert len(backups) == 1 and backups[0].read_text() == "audio: [\n"
    assert len(messages) == 1 and f"kept it as {backups[0]}" in messages[0]
    assert "could not back it up" not in messages[0]
