"""The high diagonal dive (a side plus up as the keeper dives): it takes his hands to the top
corner that a plain dive cannot reach, for every shipped keeper, when the guess is timed."""

import numpy as np
import pytest

from game.content import load_content
from game.match.kick import RUNUP_TIME, dive_kind, zone_point
from game.physics import KeeperSpec, MatchWorld, Shot
from game.physics.constants import FRAME_DT
from game.physics.keeper import PART_NAMES, KeeperBody

HAND = PART_NAMES.index("hand_l")  # his left hand leads a dive to +x
TOP_CORNER = zone_point((1, 1), (RUNUP_TIME, RUNUP_TIME))  # the top-right zone's shot, held
# the README's way (game.match.kick): (2.75, 2.08)
KEEPERS = {name: KeeperSpec(**c.keeper_numbers())
           for name, c in sorted(load_content().characters.items())}


def closest_hand(spec: KeeperSpec, kind: str, point=TOP_CORNER) -> float:
    """How near (m) the leading glove's surface comes to `point` over a second of the dive."""
    body = KeeperBody(spec)
    body.dive(kind, 0.0)
    best, t = np.inf, 0.0
    for _ in range(60):
        body.update(t, FRAME_DT, None)
        t += FRAME_DT
        hand = body.capsules[HAND]
        best = min(best, float(np.hypot(hand[0] - point[0], hand[1] - point[1]) - hand[6]))
    return best


SHOT = Shot(28.0, *TOP_CORNER)


def outcome(spec: KeeperSpec, kind: str, lead: float, shot: Shot = SHOT) -> str:
    world = MatchWorld(preset="low", keeper=spec, net=False, flags=0, diagnostics=False)
    world.keeper_dive(kind)
    for _ in range(round(lead / FRAME_DT)):
        world.step()
    world.kick(shot)
    while world.outcome is None:
        world.step()
    return world.outcome.kind


def test_side_and_up_at_the_dive_is_the_high_diagonal_dive():
    assert dive_kind(1.0, 1.0) == "high_right" and dive_kind(-1.0, 1.0) == "high_left"
    assert dive_kind(1.0, 0.0) == "right" and dive_kind(0.0, 1.0) == "up"


@pytest.mark.parametrize("name", KEEPERS)
def test_the_high_dive_reaches_the_top_corner_and_the_low_dive_does_not(name):
    spec = KEEPERS[name]
    assert closest_hand(spec, "high_right") < 0.3
    assert closest_hand(spec, "right") > 0.6


@pytest.mark.parametrize("name", KEEPERS)
def test_a_timed_high_dive_saves_a_top_corner_shot(name):
    spec = KEEPERS[name]
    assert outcome(spec, "high_right", lead=0.3) == "saved"
    assert outcome(spec, "right", lead=0.3) == "goal"  # the plain dive goes under it
    assert outcome(spec, "high_left", lead=0.3) == "goal"  # the wrong side


def test_the_high_dive_mirrors_to_the_left():
    spec = KEEPERS["gale"]
    assert outcome(spec, "high_left", 0.3, Shot(28.0, -TOP_CORNER[0], TOP_CORNER[1])) == "saved"
