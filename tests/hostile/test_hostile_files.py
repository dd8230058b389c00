"""Every other file the game and its tools read, at its worst: content, replays and scripts from
the corpus (and FIFOs, device links and outsiders made here), run through the real commands.
Each refusal is one line, `file[:line]: field: message`, with exit 1 for `game.content check`
and 2 for a bad replay or script; the game itself goes on without the refused item.
"""

from __future__ import annotations

import json
import os
import shutil

import pytest

from tests.hostile.helpers import CORPUS, ROOT, run

CONTENT = CORPUS / "content"
REPLAYS = CORPUS / "replays"
SCRIPTS = CORPUS / "scripts"


def check(*paths, home) -> tuple[int, list[str]]:
    result = run(["-m", "game.content", "check", *map(str, paths)], home, timeout=60)
    return result.returncode, result.stdout.splitlines()


@pytest.mark.parametrize(("name", "line", "message"), [
    ("nul_name.yaml", 3, "name: holds the control character \\x00"),
    ("escape_name.yaml", 3, "name: holds the control character \\x1b"),
    ("digits.yaml", 2, "format: the number 111111111111... has more than 40 characters"),
    ("deep.yaml", 27, "YAML syntax error: exceeded maximum nesting depth"),
    ("aliases.yaml", 34, "the file expands to more than 5000 values"),
])
def test_a_hostile_content_file_is_one_problem_with_its_line_and_field(tmp_path, name, line,
                                                                      message):
    path = CONTENT / "characters" / name
    code, lines = check(path, home=tmp_path)  # an alias bomb that hung would hit the timeout
    assert code == 1
    assert len(lines) == 1 and lines[0].startswith(
        f"tests/hostile/corpus/content/characters/{name}:{line}: {message}")
    assert "\x1b" not in lines[0] and "\x00" not in lines[0]


def _content_folder(tmp_path):
    folder = tmp_path / "mod"
    (folder / "characters").mkdir(parents=True)
    return folder / "characters"


@pytest.mark.parametrize(("make", "message"), [
    (lambda p, _: os.mkfifo(p), "the file is not a regular file (a FIFO, a device or a folder)"),
    (lambda p, _: p.symlink_to("/dev/zero"), "the file is /dev/zero, a system file"),
    (lambda p, _: p.symlink_to("/proc/self/environ"), "the file is /proc/"),
    (lambda p, outside: p.symlink_to(outside), "the file is a link to "),
])
def test_a_content_file_that_is_not_a_plain_file_in_its_folder_is_refused(tmp_path, make,
                                                                          message):
    characters = _content_folder(tmp_path)
    outside = tmp_path / "elsewhere.yaml"
    shutil.copyfile(ROOT / "data" / "characters" / "titan.yaml", outside)
    make(characters / "titan.yaml", outside)
    code, lines = check(characters.parent, home=tmp_path)  # a FIFO must not hang the check
    assert code == 1
    assert len(lines) == 1  # one line: no /proc file's text leaks into it
    assert lines[0].startswith(f"{(characters / 'titan.yaml').relative_to(ROOT)}:1: {message}")


def test_the_game_starts_on_content_it_refuses(tmp_path):
    """NUL and ESC in names crashed the GL game's text; now the files are skipped at load."""
    script = tmp_path / "quit.txt"
    script.write_text("90 quit\n")
    result = run(["main.py", "--headless", "--script", str(script), "--data", str(CONTENT)],
                 tmp_path, timeout=120)
    assert result.returncode == 0
    for name in ("nul_name", "escape_name", "digits", "deep", "aliases"):
        assert f"characters/{name}.yaml: character skipped" in result.stderr
    assert "\x1b" not in result.stderr and "\x00" not in result.stderr
    assert json.loads(result.stdout)["states"] == ["loading", "menu"]


@pytest.mark.parametrize(("name", "where", "message"), [
    ("deep.json", ":1", "values are nested more than 24 deep"),
    ("seed_5000_digits.json", ":7", "seed: the number 777777777777... has more than 40 "
                                    "characters"),
    ("input_count_1e9.json", ".matches[0].kicks[0].inputs[0]", "the kick passes 216576 steps"),
    ("kick_300k_steps.json", ".matches[0].kicks[0].inputs[0]", "the kick passes 216576 steps"),
    ("many_kicks.json", ".matches[0].kicks", "51 kicks (the longest shootout); a replay holds "
                                             "at most 50"),
    ("keeper_height_99.json", ".matches[0].kicks[0].keeper.height", "99.0 is outside 1.6 to 2.1"),
    ("nan_height.json", ".matches[0].sides[0].keeper.height", "nan is outside 1.6 to 2.1"),
    ("wind_huge.json", ".matches[0].kicks[0].wind", "each part must be a finite number"),
    ("inf_wind.json", ".matches[0].kicks[0].wind", "each part must be a finite number"),
    ("name_nul.json", ".matches[0].sides[0].name", "holds the control character \\x00"),
    ("name_escape.json", ".matches[0].sides[1].name", "holds the control character \\x1b"),
])
def test_a_hostile_replay_is_exit_2_with_the_field(tmp_path, name, where, message):
    refused_replay(tmp_path, name, where, message, ["--headless"])


@pytest.mark.parametrize(("name", "where", "message"), [
    ("keeper_height_99.json", ".matches[0].kicks[0].keeper.height", "99.0 is outside 1.6 to 2.1"),
    ("inf_wind.json", ".matches[0].kicks[0].wind", "each part must be a finite number"),
    ("name_nul.json", ".matches[0].sides[0].name", "holds the control character \\x00"),
])
def test_an_export_of_a_hostile_replay_is_exit_2_with_the_field_and_no_clip(tmp_path, name,
                                                                           where, message):
    """These crashed `--export` (ValueError in the physics, NUL in the GL text)."""
    refused_replay(tmp_path, name, where, message, ["--export", str(tmp_path / "x.mp4")])


def refused_replay(tmp_path, name, where, message, extra):
    path = REPLAYS / name
    result = run(["main.py", "--replay", str(path), *extra], tmp_path, timeout=120)
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr.startswith(f"shootout: {path}{where}: {message}")
    assert result.stderr.count("\n") == 1 and "\x1b" not in result.stderr
    assert not (tmp_path / "x.mp4").exists()


@pytest.mark.parametrize(("make", "message"), [
    (lambda p: os.mkfifo(p), "the replay file is not a regular file"),
    (lambda p: p.symlink_to("/dev/zero"), "the replay file is /dev/zero, a system file"),
    (lambda p: p.write_text(" " * (9 * 1024 * 1024)), "the replay file is larger than 8388608"),
])
def test_a_replay_that_is_not_a_small_regular_file_is_refused_at_once(tmp_path, make, message):
    path = tmp_path / "match.json"
    make(path)
    result = run(["main.py", "--headless", "--replay", str(path)], tmp_path, timeout=60)
    assert result.returncode == 2
    assert result.stderr.startswith(f"shootout: {path}: {message}")


@pytest.mark.slow
def test_an_edited_outcome_is_not_identical(tmp_path):
    """Recorded here (not from the corpus) so that the kick is this physics' own, bit for bit."""
    config = tmp_path / "fast.yaml"
    config.write_text("physics:\n  preset: low\ngame:\n  replays: false\n")
    recorded = tmp_path / "match.json"
    result = run(["main.py", "--config", str(config), "--headless", "--autoplay",
                  "--save-replay", str(recorded)], tmp_path, timeout=300)
    assert result.returncode == 0
    tree = json.loads(recorded.read_text())
    tree["matches"][0]["kicks"] = tree["matches"][0]["kicks"][:1]
    kick = tree["matches"][0]["kicks"][0]
    (tmp_path / "one_kick.json").write_text(json.dumps(tree))
    played = kick["outcome"]
    kick["outcome"] = "goal" if played != "goal" else "saved"
    (tmp_path / "edited.json").write_text(json.dumps(tree))
    runs = {}
    for name in ("one_kick.json", "edited.json"):
        result = run(["main.py", "--config", str(config), "--headless", "--replay",
                      str(tmp_path / name)], tmp_path, timeout=120)
        assert result.returncode == 0
        runs[name] = json.loads(result.stdout)
    assert runs["one_kick.json"]["replay_identical"] is True
    [again] = runs["edited.json"]["kicks"]
    assert again["outcome"] == played and again["recorded_outcome"] == kick["outcome"]
    assert again["identical"] is False and runs["edited.json"]["replay_identical"] is False


@pytest.mark.parametrize(("name", "message"), [
    ("huge_frame.txt", ":1: 100000000000...: a line starts with a frame number of at most 12 "
                       "digits"),
    ("huge_hold.txt", ":1: 100000000000...: hold needs a frame count of at most 12 digits"),
    ("past_limit.txt", ":2: frame 2000000 is past the last frame a headless run plays"),
    ("control_key.txt", ":1: '\\x1b[2J\\x07' is not a pygame key name"),
])
def test_a_hostile_script_is_exit_2_with_its_line(tmp_path, name, message):
    result = run(["main.py", "--headless", "--script", str(SCRIPTS / name)], tmp_path,
                 timeout=60)
    assert result.returncode == 2
    assert result.stderr.startswith(f"shootout: {SCRIPTS / name}{message}")
    assert "\x1b" not in result.stderr and "\x07" not in result.stderr


def test_a_script_that_is_a_fifo_is_refused_at_once(tmp_path):
    path = tmp_path / "keys.txt"
    os.mkfifo(path)
    result = run(["main.py", "--headless", "--script", str(path)], tmp_path, timeout=60)
    assert result.returncode == 2
    assert result.stderr.startswith(f"shootout: {path}: the script is not a regular file")


def test_a_scene_file_that_is_a_fifo_falls_back_without_hanging(tmp_path):
    from game.scene_files import FALLBACK, SCENES_DIR, load_scenes

    folder = tmp_path / "scenes"
    shutil.copytree(SCENES_DIR, folder)
    (folder / "match.yaml").unlink()
    os.mkfifo(folder / "match.yaml")
    scenes = load_scenes(folder)
    assert scenes.get("match") == FALLBACK["match"]
    assert scenes.problems[0] == (f"{(folder / 'match.yaml').relative_to(ROOT)}:1: the file is "
                                  "not a regular file (a FIFO, a device or a folder)")


def test_checking_a_fifo_by_name_says_what_it_is_without_opening_it(tmp_path):
    characters = _content_folder(tmp_path)
    os.mkfifo(characters / "titan.yaml")
    code, lines = check(characters / "titan.yaml", home=tmp_path)
    assert code == 1
    assert lines == [f"{(characters / 'titan.yaml').relative_to(ROOT)}: not a regular file or "
                     "a folder"]
