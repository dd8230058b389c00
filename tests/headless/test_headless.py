"""Whole matches driven headless, both ways: CPU against CPU, and two players from a script."""

from __future__ import annotations

from game.match.rules import Shootout

ALL_STATES = {"loading", "menu", "select", "match", "replay", "results"}


def check_kicks_follow_the_rules(summary: dict) -> None:
    """Re-count every match from its kick list with the rules and compare with what was printed."""
    by_match: dict[int, list[dict]] = {}
    for kick in summary["kicks"]:
        by_match.setdefault(kick["match"], []).append(kick)
    assert len(by_match) == len(summary["matches"])
    for (number, kicks), match in zip(sorted(by_match.items()), summary["matches"], strict=True):
        rules = Shootout()
        for kick in kicks:
            assert not rules.finished
            assert kick["kicker_side"] == rules.kicker + 1
            rules.record(kick["scored"])
            assert kick["score"] == list(rules.score)
            assert kick["scored"] == (kick["outcome"] == "goal")
        assert rules.finished, f"match {number} stopped undecided"
        assert match["score"] == list(rules.score)
        assert match["winner_side"] == rules.winner + 1
        assert match["ended_early"] == rules.ended_early


def test_autoplay_plays_a_whole_match_through_every_state(headless):
    summary, result = headless("--autoplay", "--seed", "3")
    assert result.returncode == 0, result.stderr
    assert set(summary["states"]) == ALL_STATES
    assert summary["states"][:3] == ["loading", "menu", "select"]
    assert len(summary["matches"]) == 1
    assert summary["state_entries"]["replay"] == len(summary["kicks"])  # one replay per kick
    check_kicks_follow_the_rules(summary)
    assert summary["finite"] is True
    assert summary["frames"] > 600 and summary["startup_s"] > 0


def test_autoplay_is_deterministic_for_a_seed(headless):
    one, _ = headless("--autoplay", "--seed", "9")
    two, _ = headless("--autoplay", "--seed", "9")
    other, _ = headless("--autoplay", "--seed", "10")
    assert one["kicks"] == two["kicks"] and one["frames"] == two["frames"]
    assert (other["kicks"], other["frames"]) != (one["kicks"], one["frames"])


def test_kicks_option_plays_whole_matches_back_to_back_with_flat_memory(headless):
    summary, result = headless("--autoplay", "--kicks", "40", "--seed", "1")
    assert result.returncode == 0, result.stderr
    assert len(summary["kicks"]) >= 40
    assert len(summary["matches"]) >= 3
    check_kicks_follow_the_rules(summary)
    memory = summary["memory_mb"]
    assert memory["end"] - memory["after_10_kicks"] < 15  # 30 more kicks grow it by < 15 MB
    assert summary["finite"] is True


def test_saved_replay_plays_back_bit_for_bit(headless, tmp_path):
    path = tmp_path / "match.json"
    played, result = headless("--autoplay", "--seed", "5", "--save-replay", str(path))
    assert result.returncode == 0, result.stderr
    assert path.exists() and not list(tmp_path.glob("match.json.*"))
    replayed, result = headless("--replay", str(path))
    assert result.returncode == 0, result.stderr
    assert replayed["replay_identical"] is True
    assert [k["outcome"] for k in replayed["kicks"]] == [k["outcome"] for k in played["kicks"]]
    assert all(k["identical"] for k in replayed["kicks"])


def test_a_damaged_replay_names_the_file_and_field(headless, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"format": "shootout-replay", "version": 1, "matches": [{"seed": "x"}]}')
    summary, result = headless("--replay", str(path))
    assert result.returncode == 2 and summary is None
    assert f"{path}.matches[0]" in result.stderr


def two_player_script(end: int) -> str:
    """Player 1 kicks straight and low; player 2 holds up + right the whole match, so as kicker
    they blaze over or wide and as keeper they dive right: player 1 wins, early or in sudden death.
    Both tap their shoot key every 20 frames (meter start, meter stop, dive, replay skip)."""
    lines = ["# two players on one keyboard", "20 tap return  # Two players",
             "40 tap left shift", "41 tap right shift", "80 down up", "80 down right"]
    for frame in range(100, end, 20):
        lines += [f"{frame} tap left shift", f"{frame} tap right shift"]
    lines += [f"{end + 10} tap return  # leave the results", f"{end + 40} quit"]
    return "\n".join(lines) + "\n"


def test_two_players_play_a_match_from_a_script(headless, tmp_path):
    script = tmp_path / "match.txt"
    script.write_text(two_player_script(9000))
    summary, result = headless("--script", str(script))
    assert result.returncode == 0, result.stderr
    assert ALL_STATES - {"loading"} <= set(summary["states"])
    assert summary["state_entries"]["menu"] == 2  # back at the menu after the results
    check_kicks_follow_the_rules(summary)
    match = summary["matches"][0]
    assert match["winner_side"] == 1
    assert all(not k["scored"] for k in summary["kicks"] if k["kicker_side"] == 2)
    assert summary["frames"] == 9000 + 40


def test_a_bad_script_line_names_file_and_line(headless, tmp_path):
    script = tmp_path / "bad.txt"
    script.write_text("10 tap return\n20 press z\n")
    summary, result = headless("--script", str(script))
    assert result.returncode == 2
    assert f"{script}:2" in result.stderr and "press" in result.stderr


def test_no_audio_device_means_silence_and_one_message(headless):
    summary, result = headless("--autoplay", "--seed", "2",
                               env={"SDL_AUDIODRIVER": "no_such_audio_driver"})
    assert result.returncode == 0, result.stderr
    lines = [line for line in result.stderr.splitlines() if "audio" in line]
    assert len(lines) == 1 and "without sound" in lines[0]
    assert len(summary["kicks"]) >= 6
