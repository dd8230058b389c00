"""The special key in a real headless match from a script: each side's power starts only while
that side keeps, never more often than its character's limit, and the saved replay (with the
power-ups that appeared) plays back bit for bit."""

from __future__ import annotations

import json

import pytest

from game.content import load_content

from .test_headless import check_kicks_follow_the_rules, two_player_script


@pytest.mark.slow
def test_special_keys_in_a_scripted_match_respect_the_powers_limits(headless, tmp_path):
    lines = two_player_script(6000).splitlines()
    # both players also tap their special key (left ctrl / right ctrl) every 20 frames
    lines[6:6] = [f"{f} tap {k}" for f in range(105, 6000, 20) for k in ("left ctrl",
                                                                         "right ctrl")]
    script = tmp_path / "specials.txt"
    script.write_text("\n".join(lines) + "\n")
    saved = tmp_path / "match.json"
    summary, result = headless("--script", str(script), "--save-replay", str(saved))
    assert result.returncode == 0, result.stderr
    check_kicks_follow_the_rules(summary)
    saved_matches = json.loads(saved.read_text())["matches"]
    match = saved_matches[0]  # (the script's shoot taps go on into more matches after it)
    characters = load_content().characters
    uses = [0, 0]
    for kick in match["kicks"]:
        for step, side in kick["powers_started"]:
            assert side == 1 - kick["kicker"]  # only the keeping side's power starts
            assert step > 0
            uses[side] += 1
    for side, info in enumerate(match["sides"]):
        power = characters[info["character"]].power
        assert 1 <= uses[side], f"side {side}'s special key never started {power.name}"
        if power.uses is not None:  # pressed all match long: it stops exactly at its cap
            assert uses[side] == power.uses
    replayed, result = headless("--replay", str(saved))
    assert result.returncode == 0, result.stderr
    assert replayed["replay_identical"] is True
    assert [k["outcome"] for k in replayed["kicks"]] == [
        k["outcome"] for m in saved_matches for k in m["kicks"]]
