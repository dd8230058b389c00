"""The keeper's clips in physics: they pose the capsules the ball meets, they leave the parts
that decide a save where the dive puts them, and a keeper gets up and reacts to the outcome."""

from __future__ import annotations

import numpy as np
import pytest

from game.anim import keeper as clips
from game.physics import KeeperSpec, MatchWorld, Shot
from game.physics.constants import FRAME_DT
from game.physics.keeper import CATCHING_PARTS, LIE_TIME, PART_NAMES, PUSH_TIME, KeeperBody

SAVING = [PART_NAMES.index(n) for n in CATCHING_PARTS + ("head",)]
HANDS = [PART_NAMES.index("hand_l"), PART_NAMES.index("hand_r")]
HEAD = PART_NAMES.index("head")


def run(body: KeeperBody, t: float, seconds: float) -> float:
    for _ in range(round(seconds / FRAME_DT)):
        body.update(t, FRAME_DT, None)
        t += FRAME_DT
    return t


@pytest.mark.parametrize("kind", ["left", "right", "high_left", "high_right", "up"])
def test_in_flight_the_clip_moves_only_the_legs(kind):
    """From take-off to landing the trunk, arms, hands and head are exactly where the dive
    puts them: the clip bends his legs and nothing that decides a save."""
    body = KeeperBody(KeeperSpec())
    body.dive(kind, 0.0)
    t, flying, legs_moved = 0.0, 0, False
    for _ in range(60):
        body.update(t, FRAME_DT, None)
        t += FRAME_DT
        if t - body.launch_time > PUSH_TIME + 2 * FRAME_DT and not body.grounded:
            flying += 1
            bare = body.pose({})
            assert np.array_equal(body.capsules[SAVING], bare[SAVING]), t
            legs_moved |= not np.array_equal(body.capsules, bare)
    assert flying > 5 and legs_moved


def test_the_ready_stance_bounces_and_a_side_step_shuffles():
    body = KeeperBody(KeeperSpec())
    heads = []
    t = 0.0
    for _ in range(60):
        body.update(t, FRAME_DT, None)
        t += FRAME_DT
        heads.append(body.capsules[HEAD, 1])
    assert body.body_track.clip is clips.READY
    assert 0.005 < max(heads) - min(heads) < 0.03
    body.move(1.0)
    t = run(body, t, 0.2)
    assert body.body_track.clip is clips.SIDE_STEP_RIGHT
    legs = body.capsules[[PART_NAMES.index("leg_l"), PART_NAMES.index("leg_r")]]
    assert legs[0, 3] - legs[0, 0] != pytest.approx(-(legs[1, 3] - legs[1, 0]), abs=0.01)


def test_a_diver_lies_until_the_kick_is_decided_then_gets_up_and_reacts():
    body = KeeperBody(KeeperSpec())
    body.dive("right", 0.0)
    t = run(body, 0.0, 2.0)
    assert body.grounded and body.pelvis[1] < 0.3  # undecided: he stays down
    body.react("goal", t)
    t = run(body, t, LIE_TIME + 0.1)
    assert body.body_track.clip is clips.GET_UP
    t = run(body, t, clips.GET_UP_TIME)
    assert body.up and body.pelvis[1] == body.standing_height() and body.roll == 0.0
    t = run(body, t, 1.0)
    assert body.body_track.clip is clips.SLUMP
    assert body.capsules[HANDS, 1].max() < body.pelvis[1] + 0.1  # arms hanging


def test_a_keeper_throws_his_arms_up_after_a_save_and_drops_them_after_a_goal():
    still = KeeperBody(KeeperSpec())
    run(still, 0.0, 1.0)
    stance = still.capsules.copy()
    shoulders = stance[PART_NAMES.index("torso"), 4]
    assert np.all(stance[HANDS, 1] < shoulders)  # the ready stance: hands low
    happy, sad = KeeperBody(KeeperSpec()), KeeperBody(KeeperSpec())
    for body, kind in ((happy, "saved"), (sad, "goal")):
        u = run(body, 0.0, 1.0)
        body.react(kind, u)
        run(body, u, 1.0)
    up, down = happy.capsules, sad.capsules
    assert np.all(up[HANDS, 1] > up[HEAD, 1])
    assert up[HANDS[0], 0] > up[HANDS[1], 0]  # a V: his left hand on his left (+x)
    assert np.all(down[HANDS, 1] < stance[HANDS, 1])  # hanging lower than in his stance
    assert down[HEAD, 1] < stance[HEAD, 1]


def test_a_catch_pulls_the_hands_in_and_a_parry_gives_a_little():
    spans = {}
    for kind in ("catch", "parry", ""):
        body = KeeperBody(KeeperSpec())
        t = run(body, 0.0, 0.5)
        if kind:
            body.touched(kind, t)
        run(body, t, 0.2)
        caps = body.capsules
        arm = PART_NAMES.index("arm_l")
        spans[kind] = float(np.linalg.norm(caps[arm, 3:6] - caps[arm, 0:3]))
    assert spans["catch"] < spans["parry"] < spans[""]


def test_a_caught_ball_sets_the_world_keeper_catching_and_then_celebrating():
    def play() -> tuple[MatchWorld, list[np.ndarray]]:
        world = MatchWorld(preset="low", net=False, flags=0)
        world.reset()
        world.kick(Shot(14.0, 0.0, 1.2))  # at his chest, slow enough to hold
        seen = []
        for _ in range(200):
            world.step()
            seen.append(world.keeper_capsules.copy())
        return world, seen

    world, seen = play()
    assert world.outcome is not None and world.outcome.kind == "saved"
    assert world.keeper.touch == "catch" and world.keeper.mood == "celebrate"
    caps = world.keeper_capsules
    assert np.all(caps[HANDS, 1] > caps[HEAD, 1])  # ball and all, over his head
    _, again = play()  # and a replay poses him the same, bit for bit
    assert all(np.array_equal(a, b) for a, b in zip(seen, again, strict=True))
