"""A modder's bad file gets its own clear `file:line: field: message`, and the game goes on.

Each story breaks one copy of a shipped character in a content folder made in tmp_path, then
asserts the exact line and field that `python -m game.content check` prints, and that the game's
loader skips only that character.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from content_helpers import edit, make_content_folder

from game.content import check_paths, load_content, reload_content
from game.content.__main__ import main as content_main
from game.content.fields import shown_path as shown


def check_lines(path: Path, capsys) -> tuple[int, list[str]]:
    """Run the check command on one path; its exit code and printed problem lines."""
    code = content_main(["check", str(path)])
    return code, capsys.readouterr().out.strip().splitlines()


def titan(folder: Path) -> Path:
    return folder / "characters" / "titan.yaml"


def test_the_shipped_copies_are_clean(content_folder, capsys):
    code, lines = check_lines(content_folder, capsys)
    assert code == 0
    assert lines == ["ok: 6 file(s) checked"]


def test_a_syntax_error_names_its_line(content_folder, capsys):
    line = edit(titan(content_folder), "  reach: 0.95", "  reach: [0.95")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert len(lines) == 1
    where, message = lines[0].split(": ", 1)
    assert where.endswith("characters/titan.yaml:" + str(line + 1))  # YAML notices on the next
    assert message.startswith("YAML syntax error:")


def test_a_wrong_type_names_the_field(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "  speed: 3.6", "  speed: fast")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line}: stats.speed: 'fast' is not allowed; "
                     "expected a number from 1 to 8 m/s"]


def test_an_out_of_range_number_states_the_range(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "  height: 2.04", "  height: 2.5")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line}: body.height: 2.5 is not allowed; "
                     "expected a number from 1.6 to 2.1 m"]


def test_an_effect_parameter_out_of_its_range(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "      scale: 1.1", "      scale: 9")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line}: power.effects[0].scale: 9 is not "
                     "allowed; expected a number from 0.6 to 1.5"]


def test_an_unknown_key_is_an_error_with_a_hint(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "  reach: 0.95", "  reach: 0.95\n  raech: 0.9")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line + 1}: body.raech: unknown field 'raech' "
                     "(allowed: height, reach); did you mean 'reach'?"]


def test_an_unknown_effect_type(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "    - type: grow", "    - type: explode")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line}: power.effects[0].type: unknown effect "
                     "type 'explode' (known: grow, speed_burst, slow_ball, gust, sticky_gloves)"]


def test_a_missing_file_it_names_is_an_error_for_check(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "video: videos/titan.mp4", "video: videos/nobody.mp4")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert len(lines) == 1
    assert lines[0].startswith(f"{where}:{line}: video: 'videos/nobody.mp4' "
                               "does not exist (looked for ")
    assert lines[0].endswith("videos/nobody.mp4)")


def test_a_missing_file_is_only_a_warning_in_the_game(content_folder):
    line = edit(titan(content_folder), "flag: textures/flag_titan.png",
                "flag: textures/flag_nobody.png")
    content = load_content(base_dir=content_folder)
    assert "titan" in content.characters  # still loads; the renderer flies a plain flag
    assert content.characters["titan"].missing_files == ("flag",)
    assert len(content.problems) == 1
    assert f"titan.yaml:{line}: flag: " in content.problems[0]
    assert content.problems[0].endswith("(warning: the game shows a stand-in)")
    assert content.warnings == content.problems


@pytest.mark.parametrize("outside", ["../secret.png", "textures/../../secret.png", "/etc/x.png"])
def test_a_path_outside_its_folder_is_refused(content_folder, capsys, outside):
    where = shown(titan(content_folder))
    (content_folder.parent / "secret.png").write_bytes(b"not yours")
    line = edit(titan(content_folder), "flag: textures/flag_titan.png", f"flag: {outside}")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert len(lines) == 1
    assert lines[0].startswith(f"{where}:{line}: flag: '{outside}' ")
    assert ("points outside its content folder" in lines[0]
            or "must be a relative path inside the content folder" in lines[0])
    assert load_content(base_dir=content_folder).characters.keys() == {
        "blitz", "frost", "gale", "velcro"}


def test_a_nul_in_a_path_is_refused_as_a_control_character(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "flag: textures/flag_titan.png",
                'flag: "textures/a\\0b.png"')
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line}: flag: holds the control character \\x00"]
    assert load_content(base_dir=content_folder).characters.keys() == {
        "blitz", "frost", "gale", "velcro"}


@pytest.mark.parametrize(("name", "why"), [
    ("textures/" + "x" * 300 + ".png", "File name too long"),
])
def test_a_path_the_system_cannot_use_is_a_problem_not_a_crash(content_folder, capsys, name,
                                                                why):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "flag: textures/flag_titan.png", f"flag: {name}")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert len(lines) == 1
    assert lines[0].startswith(f"{where}:{line}: flag: 'textures/")
    assert lines[0].endswith(f"is not a file name this system can use ({why})")
    assert load_content(base_dir=content_folder).characters.keys() == {
        "blitz", "frost", "gale", "velcro"}


def test_a_symlink_out_of_the_folder_is_refused(content_folder, capsys):
    where = shown(titan(content_folder))
    (content_folder.parent / "secret.png").write_bytes(b"not yours")
    (content_folder / "textures" / "link.png").symlink_to(content_folder.parent / "secret.png")
    line = edit(titan(content_folder), "flag: textures/flag_titan.png", "flag: textures/link.png")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines[0].startswith(f"{where}:{line}: flag: 'textures/link.png' "
                               "points outside its content folder")


def test_a_missing_field_names_its_map(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "  dive: 4.6\n", "")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line - 2}: stats: missing field 'dive' "
                     "(Dive launch speed: a number from 2 to 9 m/s)"]


def test_a_power_needs_a_limit(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "    uses: 2", "    {}")
    edit(titan(content_folder), "  limit:\n    {}", "  limit: {}")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line - 1}: power.limit: give at least one of: "
                     "uses, cooldown"]


def test_an_unsupported_format_version(content_folder, capsys):
    where = shown(titan(content_folder))
    edit(titan(content_folder), "format: 1", "format: 2")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:2: format: 2 is not allowed; expected a whole "
                     "number from 1 to 1"]


def test_every_problem_in_a_file_is_reported_at_once(content_folder, capsys):
    a = edit(titan(content_folder), "  speed: 3.6", "  speed: 30")
    b = edit(titan(content_folder), '  shirt: "#8e2b2b"', "  shirt: red")
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert [line.split(": ")[0].rsplit(":", 1)[1] for line in lines] == [str(b), str(a)]


def test_a_broken_character_is_skipped_and_the_others_load(content_folder):
    edit(titan(content_folder), "  speed: 3.6", "  speed: fast")
    content = load_content(base_dir=content_folder)
    assert sorted(content.characters) == ["blitz", "frost", "gale", "velcro"]
    assert content.problems[0].endswith("stats.speed: 'fast' is not allowed; expected a number "
                                        "from 1 to 8 m/s")
    assert content.problems[1].endswith("titan.yaml: character skipped: fix the problems above")
    assert content.warnings == []


def test_a_broken_powerup_is_skipped(content_folder, capsys):
    path = content_folder / "powerups" / "big_gloves.yaml"
    line = edit(path, "chance: 0.2", "chance: 1.5")
    code, lines = check_lines(path, capsys)
    assert code == 1
    assert lines == [f"{shown(path)}:{line}: chance: 1.5 is not allowed; expected a number "
                     "from 0 to 1"]
    assert load_content(base_dir=content_folder).powerups == {}


def test_a_mod_folder_adds_a_character_and_overrides_one_by_name(tmp_path):
    base = make_content_folder(tmp_path / "data")
    mod = make_content_folder(tmp_path / "mod", characters=("titan",), powerups=())
    edit(titan(mod), "name: Titan", "name: Titan Mk II")
    edit(titan(mod), "  height: 2.04", "  height: 2.10")
    (mod / "characters" / "titan.yaml").rename(mod / "characters" / "colossus.yaml")
    make_content_folder(tmp_path / "mod2", characters=("titan",), powerups=())
    edit(titan(tmp_path / "mod2"), "  height: 2.04", "  height: 1.99")

    content = load_content([mod, tmp_path / "mod2"], base_dir=base)

    assert sorted(content.characters) == ["blitz", "colossus", "frost", "gale", "titan",
                                          "velcro"]
    assert content.characters["colossus"].name == "Titan Mk II"  # added
    assert content.characters["colossus"].height == 2.10
    assert content.characters["titan"].height == 1.99  # overridden by the later folder
    assert content.characters["titan"].source == titan(tmp_path / "mod2")
    assert content.overridden == {"character:titan": titan(base)}
    assert content.problems == []


def test_a_power_is_looked_up_by_character_id_after_mods(tmp_path):
    base = make_content_folder(tmp_path / "data")
    mod = make_content_folder(tmp_path / "mod", characters=("titan",), powerups=())
    edit(titan(mod), "  name: Colossus", "  name: Titanic")
    content = load_content([mod], base_dir=base)
    assert content.power_of("titan").name == "Titanic"  # the mod's, not the base folder's
    assert content.power_of("frost") is content.characters["frost"].power
    assert content.power_of("nobody") is None


def test_check_takes_mod_folders(tmp_path, capsys):
    mod = make_content_folder(tmp_path / "mod", characters=("gale",), powerups=())
    line = edit(mod / "characters" / "gale.yaml", "      gust: 0.3", "      gust: -1")
    code = content_main(["check", str(titan(make_content_folder(tmp_path / "data"))),
                         "--data", str(mod)])
    lines = capsys.readouterr().out.strip().splitlines()
    assert code == 1
    gale = shown(mod / "characters" / "gale.yaml")
    assert lines == [f"{gale}:{line}: power.effects[0].gust: -1 is not allowed; expected a "
                     "number from 0 to 1"]


def test_reload_picks_up_an_edit_without_restarting(content_folder):
    content = load_content(base_dir=content_folder)
    assert content.characters["blitz"].speed == 6.4
    edit(content_folder / "characters" / "blitz.yaml", "  speed: 6.4", "  speed: 7.5")
    (content_folder / "characters" / "frost.yaml").write_text("format: [\n")
    reloaded = reload_content(content)
    assert reloaded.characters["blitz"].speed == 7.5
    assert "frost" not in reloaded.characters
    assert reloaded.problems[0].split(": ", 1)[1].startswith("YAML syntax error")
    assert reloaded.folders == content.folders


def test_a_file_name_must_be_an_id(content_folder):
    (content_folder / "characters" / "titan.yaml").rename(
        content_folder / "characters" / "Big Titan.yaml")
    problems, checked = check_paths([content_folder])
    assert checked == 6
    assert [p.message for p in problems] == [
        "the file name 'Big Titan.yaml' must be an id: lower-case letters, digits, _ or -, "
        "at most 32, then .yaml"]


def test_check_says_what_kind_a_loose_file_cannot_be(tmp_path, capsys):
    loose = tmp_path / "titan.yaml"
    loose.write_text("format: 1\n")
    code, lines = check_lines(loose, capsys)
    assert code == 1
    assert lines == [f"{shown(loose)}:1: put the file in a characters/ or powerups/ folder so "
                     "its kind is known"]


def test_the_shipped_content_is_valid_apart_from_media_still_to_come():
    """data/ as shipped: every character and power-up loads; at most the named media is missing
    (the media and render work makes the videos and flags)."""
    problems, checked = check_paths()
    assert checked == 8
    assert [str(p) for p in problems if not p.missing_file] == []
    content = load_content()
    assert sorted(content.characters) == ["blitz", "frost", "gale", "titan", "velcro"]
    assert sorted(content.powerups) == ["big_gloves", "shrink", "tailwind"]
    for character in content.characters.values():
        assert character.video.name == f"{character.id}.mp4"
        assert character.flag.name == f"flag_{character.id}.png"


def test_the_check_command_exit_codes(content_folder):
    import subprocess
    import sys

    def run(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "game.content", "check", *args],
                              capture_output=True, text=True, timeout=60)

    clean = run(str(content_folder))
    line = edit(titan(content_folder), "  dive: 4.6", "  dive: 99")
    broken = run(str(content_folder))
    assert (clean.returncode, clean.stdout) == (0, "ok: 6 file(s) checked\n")
    assert broken.returncode == 1
    assert broken.stdout.splitlines() == [
        f"{shown(titan(content_folder))}:{line}: stats.dive: 99 is not allowed; expected a "
        "number from 2 to 9 m/s"]


def test_a_missing_mod_folder_is_reported_and_the_game_loads(content_folder, tmp_path):
    content = load_content([tmp_path / "nowhere"], base_dir=content_folder)
    assert len(content.characters) == 5
    assert content.problems == [f"{shown(tmp_path / 'nowhere')}: content folder not found; "
                                "skipped"]


BAD_VALUES = ["~", "[]", "{}", "text", "1" * 400, "-1.0e+400", ".nan", "true", "[1, [2]]", "''"]


@pytest.mark.parametrize("name", ["characters/titan.yaml", "characters/gale.yaml",
                                  "powerups/big_gloves.yaml"])
def test_no_bad_value_anywhere_makes_the_checker_raise(content_folder, name):
    """Every field of a shipped file, set to each kind of bad value: a problem, no crash."""
    path = content_folder / name
    original = path.read_text().splitlines()
    fields = [i for i, line in enumerate(original) if ":" in line and not line.startswith("#")]
    assert len(fields) >= 8
    for i in fields:
        key = original[i].split(":", 1)[0]
        for value in BAD_VALUES:
            lines = list(original)
            lines[i] = f"{key}: {value}"
            path.write_text("\n".join(lines) + "\n")
            problems, checked = check_paths([path])
            assert checked == 1
            if problems == []:  # a few fields take text: '...text' is a fine description
                assert value == "text" and key.strip() in ("name", "description"), (key, value)
                continue
            assert all(p.line >= 1 for p in problems), (key, value, problems)


def test_a_hair_style_the_game_cannot_draw_names_its_line(content_folder, capsys):
    where = shown(titan(content_folder))
    line = edit(titan(content_folder), "  hair: bald", "  hair: afro")
    bulk = edit(titan(content_folder), "  bulk: 1.55", "  bulk: 0.7")  # narrower than he is
    code, lines = check_lines(titan(content_folder), capsys)
    assert code == 1
    assert lines == [f"{where}:{line}: look.hair: 'afro' is not allowed; expected one of: "
                     "short, long, bald, mohawk",
                     f"{where}:{bulk}: look.bulk: 0.7 is not allowed; expected a number from "
                     "1 to 1.8"]
