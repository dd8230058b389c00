"""Replay files read back: a damaged field is a ReplayError naming the file and the field."""

from __future__ import annotations

import copy
import json

import pytest

from game import replay
from game.match.kick import KickSetup
from game.match.session import Side, default_keeper


def good_tree() -> dict:
    kick = replay.ReplayKick(KickSetup(0, 0, 5, default_keeper(), wind=(1.5, 0.0, 0.0)),
                             [(0, 0), (0, 0), (1, 0)], "goal", ["0x0p+0"] * 3)
    match = replay.ReplayMatch(1, "medium", (Side("A"), Side("B")), [kick], (1, 0), 0)
    return json.loads(replay.to_json(replay.Replay("game.physics", [match])))


def test_a_saved_replay_reads_back_the_same(tmp_path):
    path = tmp_path / "r.json"
    path.write_text(json.dumps(good_tree()))
    match = replay.load(path).matches[0]
    assert match.score == (1, 0) and match.sides[0].primary == (0.85, 0.15, 0.15)
    assert match.kicks[0].setup.wind == (1.5, 0.0, 0.0)
    assert match.kicks[0].inputs == [(0, 0), (0, 0), (1, 0)]


@pytest.mark.parametrize("field, damage", [
    ("matches[0].kicks[0].wind", lambda t: t["matches"][0]["kicks"][0].update(wind=["a", 0, 0])),
    ("matches[0].kicks[0].wind", lambda t: t["matches"][0]["kicks"][0].update(wind=[1.0])),
    ("matches[0].kicks[0].kicker", lambda t: t["matches"][0]["kicks"][0].update(kicker=2)),
    ("matches[0].kicks[0].preset", lambda t: t["matches"][0]["kicks"][0].update(preset="ultra")),
    ("matches[0].kicks[0].seed", lambda t: t["matches"][0]["kicks"][0].update(seed=-5)),
    ("matches[0].score", lambda t: t["matches"][0].update(score=3)),
    ("matches[0].sides[1].primary", lambda t: t["matches"][0]["sides"][1].update(primary=7)),
    ("matches[0].kicks[0].keeper.height",
     lambda t: t["matches"][0]["kicks"][0]["keeper"].update(height="tall")),
])
def test_a_damaged_field_is_named(tmp_path, field, damage):
    tree = copy.deepcopy(good_tree())
    damage(tree)
    path = tmp_path / "r.json"
    path.write_text(json.dumps(tree))
    with pytest.raises(replay.ReplayError) as caught:
        replay.load(path)
    assert str(caught.value).startswith(f"{path}.{field}: ")
    assert "<class" not in str(caught.value)  # plain words, not Python's type reprs
