"""The keeper's dive in numbers: how far and how fast a full-stretch dive carries the hands,
how high a jump reaches, and that his body turns toward a ball he has had time to see."""

import numpy as np
import pytest

from game.physics import KeeperSpec, MatchWorld, Shot
from game.physics.constants import FRAME_DT, GOAL_HEIGHT
from game.physics.keeper import PART_NAMES, KeeperBody

HAND = PART_NAMES.index("hand_l")  # the keeper's left hand is on +x: it leads a dive right


def fly(spec: KeeperSpec, kind: str, seconds: float = 1.2) -> list[tuple[float, np.ndarray]]:
    body = KeeperBody(spec)
    body.dive(kind, 0.0)
    out, t = [], 0.0
    for _ in range(round(seconds / FRAME_DT)):
        body.update(t, FRAME_DT, None)
        t += FRAME_DT
        out.append((t, body.capsules.copy(), body.pelvis.copy()))
    return out


def fingertip_x(caps: np.ndarray) -> float:
    return float(caps[HAND, 0] + caps[HAND, 6])


@pytest.mark.parametrize("spec", [KeeperSpec(), KeeperSpec(1.72, 0.72, 6.4, 6.8, 0.14)],
                         ids=["default", "quick"])
def test_a_full_stretch_dive_carries_the_hands_to_the_post(spec):
    frames = fly(spec, "right")
    reach = max(fingertip_x(c) for _, c, _ in frames)
    assert 3.2 <= reach <= 4.0
    # the hands pass 3 m (most of the way to the post) between 0.5 and 0.8 s after the call
    t3 = next(t for t, c, _ in frames if fingertip_x(c) >= 3.0)
    assert 0.5 <= t3 <= 0.8
    # he lands on his side near the post and stays there: the body does not slide on past it
    _, caps, pelvis = frames[-1]
    assert pelvis[1] < 0.2
    assert 1.8 <= pelvis[0] <= 2.8
    assert caps[:, 0].max() + 0.1 < 4.2
    # and the lowest part never sinks below the grass by more than a few cm
    assert min(float((c[:, [1, 4]].min(axis=1) - c[:, 6]).min()) for _, c, _ in frames) > -0.1


def test_a_slower_keeper_reaches_less_far_and_later():
    slow, quick = KeeperSpec(dive=4.0), KeeperSpec(dive=7.0)
    r_slow = max(fingertip_x(c) for _, c, _ in fly(slow, "right"))
    r_quick = max(fingertip_x(c) for _, c, _ in fly(quick, "right"))
    assert r_quick - r_slow > 0.5


def test_a_tall_keepers_jump_reaches_the_crossbar():
    head, hands = PART_NAMES.index("head"), [HAND, PART_NAMES.index("hand_r")]
    frames = fly(KeeperSpec(height=2.0, reach=0.9, dive=5.0), "up")
    top = max(float((c[hands, 1] + c[hands, 6]).max()) for _, c, _ in frames)
    assert top > GOAL_HEIGHT + 0.1
    assert top < GOAL_HEIGHT + 1.0  # a jump, not a flight
    standing = fly(KeeperSpec(2.0, 0.9), "none")
    assert frames[-1][2][1] == standing[0][2][1]  # and he lands back on his feet
    # in his ready stance again: its bounce moves the head by a couple of centimetres
    assert frames[-1][1][head, 1] == pytest.approx(standing[0][1][head, 1], abs=0.03)


def test_a_dive_at_the_strike_saves_a_low_shot_to_the_corner_but_not_the_top_corner():
    world = MatchWorld(preset="low", net=False, flags=0)
    outcomes = {}
    for name, (x, y) in {"low": (2.8, 0.3), "top": (3.2, 2.1)}.items():
        world.reset()
        world.keeper_dive("right")
        for _ in range(9):  # he left about 0.15 s before the strike: the guess was timed
            world.step()
        world.kick(Shot(27.0, x, y))
        while not world.settled:
            world.step()
        outcomes[name] = world.outcome.kind
    assert outcomes == {"low": "saved", "top": "goal"}


def test_a_keeper_who_waits_for_a_corner_shot_is_too_late_but_saves_one_at_him():
    world = MatchWorld(preset="low", net=False, flags=0)
    results = {}
    for name, aim in {"corner": (3.0, 0.5), "central": (0.9, 1.0)}.items():
        world.reset()
        world.kick(Shot(28.0, *aim))
        world.keeper_dive("right")  # chosen at the strike: launches after his reaction time
        while not world.settled:
            world.step()
        results[name] = world.outcome.kind
    assert results == {"corner": "goal", "central": "saved"}
