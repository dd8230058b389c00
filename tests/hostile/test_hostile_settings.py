"""A player's settings file, however it is broken, never stops the game and never loses what the
player wrote: each bad value falls back alone with `file:line: field: message`, a file that cannot
be read at all is kept beside it, and a save that would drop something keeps the old file first.
"""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys

import pytest

from game import settings as S
from tests.hostile.helpers import CORPUS, ROOT, game_with_settings

SETTINGS = CORPUS / "settings"


def player_file(tmp_path, name: str):
    user = tmp_path / "config" / "shootout" / "settings.yaml"
    user.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(SETTINGS / name, user)
    return user


def backups(user):
    return sorted(user.parent.glob(user.name + ".broken-*"))


def test_one_key_clash_drops_only_that_binding_and_a_save_keeps_the_old_file(tmp_path):
    user = player_file(tmp_path, "clash.yaml")
    written = user.read_bytes()
    result = game_with_settings(user, tmp_path)
    assert result.returncode == 0
    assert result.stderr.splitlines() == [
        f"shootout: {user}:4: controls.player1.up: the key 'up' is bound twice (also to "
        "controls.player2.up); this binding uses its default 'w'"]
    assert user.read_bytes() == written  # reading never rewrites a readable file

    settings, base, _ = S.load_all(None, user)
    assert settings.bindings("player1") | {"up": None} == {
        **S.defaults().bindings("player1"), "up": None, "down": "x", "left": "z"}
    assert settings["controls.player2.shoot"] == "m" and settings["audio.master_volume"] == 0.3
    S.save_user_settings(settings.replace(audio__crowd_volume=0.1), base, user)
    assert [b.read_bytes() for b in backups(user)] == [written]  # the clash and the comment kept
    again, _, messages = S.load_all(None, user)
    assert messages == []
    assert (again["controls.player1.down"], again["controls.player1.left"],
            again["controls.player2.shoot"], again["audio.crowd_volume"]) == ("x", "z", "m", 0.1)


def test_a_section_given_twice_names_both_lines_and_keeps_both_blocks(tmp_path):
    user = player_file(tmp_path, "twice.yaml")
    result = game_with_settings(user, tmp_path)
    assert result.returncode == 0
    assert result.stderr.splitlines() == [
        f"shootout: {user}:5: audio: given twice (first on line 1); both blocks are read",
        f"shootout: {user}:7: audio.master_volume: given twice (first on line 2); the first is "
        "used"]
    settings, base, _ = S.load_all(None, user)
    assert (settings["audio.master_volume"], settings["audio.crowd_volume"],
            settings["window.width"]) == (0.3, 0.2, 800)
    written = user.read_bytes()
    S.save_user_settings(settings, base, user)
    assert [b.read_bytes() for b in backups(user)] == [written]  # the 0.9 is still somewhere


@pytest.mark.parametrize(("name", "expected"), [
    ("digits.yaml", [":2: audio.master_volume: '99999999999999999999999999999999999999"]),
    ("numbers.yaml", [":2: audio.master_volume: inf is not allowed",
                      ":3: audio.crowd_volume: nan is not allowed",
                      ":5: window.width: 99999999999999999999 is not allowed"]),
    ("menu_keys.yaml", [":3: controls.player1.shoot: 'escape' is a menu key",
                        ":4: controls.player1.special: 'p' is a menu key",
                        ":6: controls.player2.up: 'f11' is a menu key"]),
    ("control_chars.yaml", [":3: controls.player1.up: 'w\\x00' is not allowed",
                            ":4: controls.player1.down: '\\x1b[31mred' is not allowed"]),
])
def test_a_bad_value_falls_back_alone(tmp_path, name, expected):
    user = player_file(tmp_path, name)
    written = user.read_bytes()
    result = game_with_settings(user, tmp_path)
    assert result.returncode == 0
    lines = result.stderr.splitlines()
    assert len(lines) == len(expected)
    for line, start in zip(lines, expected, strict=True):
        assert line.startswith(f"shootout: {user}{start}")
    assert "\x1b" not in result.stderr and "\x00" not in result.stderr  # escaped, never raw
    assert user.read_bytes() == written and backups(user) == []
    settings, _, _ = S.load_all(None, user)
    kept = {"digits.yaml": ("window.width", 800), "numbers.yaml": ("window.height", 600),
            "menu_keys.yaml": ("controls.player2.down", "i"),
            "control_chars.yaml": ("controls.player1.left", "j")}[name]
    assert settings[kept[0]] == kept[1]
    if name == "menu_keys.yaml":  # Esc, P and F11 stay with the menus
        assert (settings["controls.player1.shoot"], settings["controls.player1.special"],
                settings["controls.player2.up"]) == ("left shift", "left ctrl", "up")


@pytest.mark.parametrize(("name", "message"), [
    ("deep.yaml", ":1: YAML syntax error"),
    ("aliases.yaml", ":8: the file expands to more than 5000 values"),
])
def test_a_file_that_cannot_be_read_as_settings_is_kept_and_the_game_starts(tmp_path, name,
                                                                             message):
    user = player_file(tmp_path, name)
    written = user.read_bytes()
    result = game_with_settings(user, tmp_path, timeout=30)  # an alias bomb must not hang
    assert result.returncode == 0
    assert result.stderr.startswith(f"shootout: {user}{message}")
    assert [b.read_bytes() for b in backups(user)] == [written]
    assert user.read_text() == S.USER_HEADER


def _fifo(user):
    os.mkfifo(user)


def _dev_zero(user):
    user.symlink_to("/dev/zero")


def _huge(user):
    user.write_text("audio:\n  master_volume: 0.5\n" + "# padding\n" * 200_000)


@pytest.mark.parametrize(("make", "message", "kind"), [
    (_fifo, "is not a regular file (a FIFO, a device or a folder)", stat.S_ISFIFO),
    (_dev_zero, "is /dev/zero, a system file", stat.S_ISLNK),
    (_huge, "is larger than 65536 bytes", stat.S_ISREG),
])
def test_a_settings_file_that_is_not_a_small_regular_file_is_moved_aside(tmp_path, make, message,
                                                                         kind):
    user = tmp_path / "config" / "shootout" / "settings.yaml"
    user.parent.mkdir(parents=True)
    make(user)
    result = game_with_settings(user, tmp_path, timeout=30)  # a FIFO must not hang the start
    assert result.returncode == 0
    assert result.stderr.startswith(f"shootout: {user}: the file {message}")
    [backup] = backups(user)
    assert kind(os.lstat(backup).st_mode)  # the thing itself, kept as it was
    if kind is stat.S_ISREG:
        assert backup.stat().st_size > 2_000_000
    assert user.read_text() == S.USER_HEADER


def test_a_symlinked_settings_file_is_written_through_its_link_with_its_mode(tmp_path):
    dotfiles = tmp_path / "dotfiles"
    dotfiles.mkdir()
    real = dotfiles / "shootout.yaml"
    real.write_text(S.USER_HEADER + "audio:\n  master_volume: 0.5\n")
    real.chmod(0o640)
    user = tmp_path / "settings.yaml"
    user.symlink_to(real)
    settings, base, messages = S.load_all(None, user)
    assert messages == [] and settings["audio.master_volume"] == 0.5
    S.save_user_settings(settings.replace(audio__master_volume=0.25), base, user)
    assert user.is_symlink() and os.readlink(user) == str(real)
    assert stat.S_IMODE(real.stat().st_mode) == 0o640
    assert S.load_all(None, user)[0]["audio.master_volume"] == 0.25
    assert backups(user) == [] and sorted(p.name for p in dotfiles.iterdir()) == ["shootout.yaml"]


SAVER = """
import sys
from game import settings as S
base = S.defaults()
a, b = base.replace(audio__master_volume=0.25), base.replace(audio__master_volume=0.75)
n = 0
while True:
    S.save_user_settings(a if n % 2 else b, base, sys.argv[1])
    n += 1
    print(n, flush=True)
"""


@pytest.mark.slow
def test_a_hundred_kills_during_saves_leave_the_old_or_the_new_file_and_no_temporary(tmp_path):
    user = tmp_path / "settings.yaml"
    versions = {S.user_settings_text(S.defaults().replace(audio__master_volume=v), S.defaults())
                for v in (0.25, 0.75)}
    left_behind = 0
    for kill in range(100):
        saver = subprocess.Popen([sys.executable, "-c", SAVER, str(user)], cwd=ROOT,
                                 stdout=subprocess.PIPE, text=True)
        for _ in range(1 + kill % 4):  # let it finish a few saves, then kill it mid-loop
            assert saver.stdout.readline()
        saver.kill()
        saver.wait(timeout=30)
        saver.stdout.close()
        assert user.read_text() in versions  # always one whole version
        left_behind += len(list(tmp_path.glob("settings.yaml.*.tmp")))
        settings, _, messages = S.load_all(None, user)  # the next start
        assert messages == [] and settings["audio.master_volume"] in (0.25, 0.75)
        assert sorted(p.name for p in tmp_path.iterdir()) == ["settings.yaml"]
    print(f"{left_behind} temporary files left by 100 kills, all removed at the next start")
