"""Whole matches driven headless, both ways: CPU against CPU, and two players from a script."""

from __future__ import annotations

import json

import pytest

from game.match.rules import Shootout

from .conftest import run_headless

ALL_STATES = {"loading", "menu", "select", "match", "replay", "results"}


def check_kicks_follow_the_rules(summary: dict) -> None:
    """Re-count every match from its kick list with the rules and compare with what was printed."""
    by_match: dict[int, list[dict]] = {}
    for kick in summary["kicks"]:
        by_match.setdefault(kick["match"], []).append(kick)
    played = sorted(by_match.items())
    if len(played) == len(summary["matches"]) + 1:  # the run ended during a last match (a
        played = played[:-1]  # script's shoot taps leave the results and start another)
    assert len(played) == len(summary["matches"])
    for (number, kicks), match in zip(played, summary["matches"], strict=True):
        rules = Shootout()
        for kick in kicks:
            assert not rules.finished
            assert kick["kicker_side"] == rules.kicker
            rules.record(kick["scored"])
            assert kick["score"] == list(rules.score)
            assert kick["scored"] == (kick["outcome"] == "goal")
        assert rules.finished, f"match {number} stopped undecided"
        assert match["score"] == list(rules.score)
        assert match["winner_side"] == rules.winner
        assert match["ended_early"] == rules.ended_early


@pytest.fixture(scope="module")
def autoplay(tmp_path_factory):
    """One CPU-vs-CPU match with no audio device, its replay saved: several tests read it."""
    home = tmp_path_factory.mktemp("autoplay")
    path = home / "match.json"
    summary, result = run_headless("--autoplay", "--seed", "3", "--save-replay", str(path),
                                   home=home, env={"SDL_AUDIODRIVER": "no_such_audio_driver"})
    return summary, result, path, home


def test_autoplay_plays_a_whole_match_through_every_state(autoplay):
    summary, result, _, _ = autoplay
    assert result.returncode == 0, result.stderr
    assert set(summary["states"]) == ALL_STATES
    assert summary["states"][:3] == ["loading", "menu", "select"]
    assert len(summary["matches"]) == 1
    assert summary["state_entries"]["replay"] == len(summary["kicks"])  # one replay per kick
    assert summary["state_entries"]["menu"] == 2  # the start, and back after the results
    check_kicks_follow_the_rules(summary)
    assert summary["finite"] is True and summary["physics"] == "game.physics"
    assert summary["frames"] > 600 and summary["startup_s"] > 0
    assert summary["hud_overflow"] == 0  # no string on any screen had to be cut


def test_the_summary_splits_the_start_into_its_parts_in_the_order_they_happened(autoplay):
    summary = autoplay[0]
    split = summary["startup_split"]
    # headless: the first step loads the title's kernels, the characters and sounds follow
    assert list(split) == ["imports", "content", "kernels", "window", "first_frame"]
    assert all(v >= 0 for v in split.values()) and split["kernels"] > 0
    # every part lies between the process start and the menu, none counted twice
    assert sum(split.values()) == pytest.approx(summary["startup_s"], abs=0.01)


def test_no_audio_device_means_silence_and_one_message(autoplay):
    summary, result, _, _ = autoplay
    lines = [line for line in result.stderr.splitlines() if "audio" in line]
    assert len(lines) == 1 and "without sound" in lines[0]


@pytest.mark.slow
def test_saved_replay_plays_back_bit_for_bit(autoplay):
    played, _, path, home = autoplay
    assert json.loads(path.read_text())["format"] == "shootout-replay"
    assert not list(path.parent.glob("match.json.*"))  # no temporary file left behind
    replayed, result = run_headless("--replay", str(path), home=home)
    assert result.returncode == 0, result.stderr
    assert replayed["replay_identical"] is True
    assert [k["outcome"] for k in replayed["kicks"]] == [k["outcome"] for k in played["kicks"]]
    assert all(k["identical"] for k in replayed["kicks"])


@pytest.mark.slow
def test_the_same_seed_plays_the_same_match_with_or_without_replays(autoplay, headless):
    played = autoplay[0]
    again, result = headless("--autoplay", "--seed", "3", replays=False)
    assert result.returncode == 0, result.stderr
    without = [{k: v for k, v in kick.items() if k != "replay_score"} for kick in again["kicks"]]
    assert without == [{k: v for k, v in kick.items() if k != "replay_score"}
                       for kick in played["kicks"]]
    assert "replay" not in again["states"]
    assert all(kick["replay_score"] is None for kick in again["kicks"])  # no replay, no score


@pytest.mark.slow
def test_kicks_option_plays_whole_matches_back_to_back_with_flat_memory(headless):
    summary, result = headless("--autoplay", "--kicks", "20", "--seed", "1", replays=False)
    assert result.returncode == 0, result.stderr
    assert len(summary["kicks"]) >= 20
    assert len(summary["matches"]) >= 2
    check_kicks_follow_the_rules(summary)
    memory = summary["memory_mb"]
    assert memory["end"] - memory["after_10_kicks"] < 15  # 10+ more kicks: under 15 MB more
    assert summary["finite"] is True


def test_a_damaged_replay_names_the_file_and_field(headless, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"format": "shootout-replay", "version": 1, "matches": [{"seed": "x"}]}')
    summary, result = headless("--replay", str(path))
    assert result.returncode == 2 and summary is None
    assert f"{path}.matches[0]" in result.stderr


def two_player_script(end: int) -> str:
    """Player 1 holds no direction, so kicks down the middle; player 2 holds down the whole match,
    so kicks low down the middle and, as keeper, jumps (shoot with no side) into player 1's shots.
    Player 1 jumps over player 2's low shots now and then: player 2 wins, player 1 never scores.
    Both tap their shoot key every 20 frames (meter start, meter stop, dive, replay skip)."""
    lines = ["# two players on one keyboard", "20 tap return  # Two players",
             "40 tap left shift", "41 tap right shift", "80 down down"]
    for frame in range(100, end, 20):
        lines += [f"{frame} tap left shift", f"{frame} tap right shift"]
    lines += [f"{end + 10} tap return  # leave the results", f"{end + 40} quit"]
    return "\n".join(lines) + "\n"


@pytest.mark.slow
def test_two_players_play_a_match_from_a_script(headless, tmp_path):
    script = tmp_path / "match.txt"
    script.write_text(two_player_script(6000))
    summary, result = headless("--script", str(script))
    assert result.returncode == 0, result.stderr
    assert ALL_STATES <= set(summary["states"])
    # back at the menu after each results screen (shoot leaves it after its guard time, so
    # the script's shoot taps go on into another match)
    entries = summary["state_entries"]
    assert entries["menu"] >= 2 and entries["menu"] - entries["results"] in (0, 1)
    check_kicks_follow_the_rules(summary)
    assert summary["hud_overflow"] == 0  # every string on every frame fitted its box
    match = summary["matches"][0]
    assert match["winner_side"] == 1
    assert all(not k["scored"] for k in summary["kicks"] if k["kicker_side"] == 0)
    assert summary["frames"] == 6000 + 40


def test_a_bad_script_line_names_file_and_line(headless, tmp_path):
    script = tmp_path / "bad.txt"
    script.write_text("10 tap return\n20 press z\n")
    summary, result = headless("--script", str(script))
    assert result.returncode == 2
    assert f"{script}:2" in result.stderr and "press" in result.stderr


def test_a_broken_settings_file_is_reported_and_the_run_goes_on(headless, tmp_path):
    user = tmp_path / "config" / "shootout" / "settings.yaml"
    user.parent.mkdir(parents=True)
    user.write_text("controls: {player1: [\n")
    script = tmp_path / "quit.txt"
    script.write_text("30 quit\n")
    summary, result = headless("--script", str(script))
    assert result.returncode == 0, result.stderr
    assert f"{user}:" in result.stderr and "YAML syntax error" in result.stderr
    assert summary["states"] == ["loading", "menu"]
    assert len(list(user.parent.glob("settings.yaml.broken-*"))) == 1


def test_a_headless_run_never_imports_opengl(tmp_path):
    import subprocess
    import sys

    from .conftest import ROOT

    script = tmp_path / "quit.txt"
    script.write_text("40 quit\n")
    code = ("import sys, main; rc = main.main(['--headless', '--script', sys.argv[1]]); "
            "print('OPENGL' if 'OpenGL' in sys.modules else 'NO_OPENGL', rc)")
    env = {"XDG_CONFIG_HOME": str(tmp_path), "PATH": "/usr/bin:/bin",
           "NUMBA_CACHE_DIR": str(ROOT / ".numba_cache")}
    result = subprocess.run([sys.executable, "-c", code, str(script)], cwd=ROOT, env=env,
                            capture_output=True, text=True, timeout=300)
    assert result.stdout.strip().splitlines()[-1] == "NO_OPENGL 0", result.stderr


def test_a_replayed_kick_the_physics_refuses_is_bad_input_named_by_its_field(autoplay, headless,
                                                                             tmp_path):
    _, _, path, _ = autoplay
    tree = json.loads(path.read_text())
    tree["matches"][0]["kicks"][0]["keeper"]["height"] = 9.0  # a nine-metre keeper
    bad = tmp_path / "giant.json"
    bad.write_text(json.dumps(tree))
    summary, result = headless("--replay", str(bad))
    assert result.returncode == 2 and summary is None
    assert result.stderr.strip() == (f"shootout: {bad}.matches[0].kicks[0].keeper.height: 9.0 "
                                     "is outside 1.6 to 2.1")


def test_every_kick_shows_its_banner_and_its_replay_starts_from_the_score_before(autoplay):
    """The decisive moment, counted in drawn frames: at 60 Hz each kick's result banner is on
    screen for at least a second (nobody skips it in autoplay), and the replay that follows
    shows the score as it stood before that kick."""
    summary = autoplay[0]
    assert summary["kicks"]
    score_before = [0, 0]
    for kick in summary["kicks"]:
        assert kick["banner_frames"] >= 60, kick
        assert kick["replay_score"] == score_before, kick
        score_before = kick["score"]
