"""Power-ups in a match: drawn from the kick's seed with each one's chance, shown in the HUD,
applied at the strike through game.content's runtime, and replayed bit for bit."""

from dataclasses import replace

import pytest

from game.content import load_content
from game.input.actions import Controls
from game.match.kick import draw_powerup, powerup_helps_keeper
from game.match.session import MatchSession, Side, replay_kick
from game.physics import KeeperSpec, MatchWorld

IDLE = [Controls(), Controls()]


@pytest.fixture(scope="module")
def powerups():
    return load_content().powerups


def quick_world(setup):
    return MatchWorld(preset="low", keeper=KeeperSpec(**setup.keeper), wind=setup.wind,
                      seed=setup.seed, net=False, flags=0, diagnostics=False)


def test_the_draw_is_deterministic_and_follows_the_chances(powerups):
    seeds = range(2000)
    first = [draw_powerup(s, powerups) for s in seeds]
    assert first == [draw_powerup(s, powerups) for s in seeds]
    # tried in id order, each with its chance: P(big_gloves) = c1, P(shrink) = (1 - c1) c2, ...
    left, expected = 1.0, {}
    for ident in sorted(powerups):
        expected[ident] = left * powerups[ident].chance
        left *= 1.0 - powerups[ident].chance
    for ident, p in expected.items():
        assert first.count(ident) / len(first) == pytest.approx(p, abs=0.03)
    assert draw_powerup(5, {}) is None
    never = {k: replace(v, chance=0.0) for k, v in powerups.items()}
    assert all(draw_powerup(s, never) is None for s in range(200))


def test_whom_a_power_up_is_for_comes_from_its_effects(powerups):
    assert powerup_helps_keeper(powerups["big_gloves"])
    assert not powerup_helps_keeper(powerups["shrink"])  # a smaller keeper helps the kicker


def run_kick(powerups, wanted: str, cpu="normal"):
    """Play kicks of a CPU match until one where `wanted` appears; return (session, kick,
    hook values seen before and after the strike)."""
    always = {wanted: replace(powerups[wanted], chance=1.0)}
    session = MatchSession((Side("A", cpu=cpu), Side("B", cpu=cpu)), seed=3,
                           world_factory=quick_world, preset="low", powerups=always)
    kick = session.kick
    assert kick.setup.powerup == wanted and kick.powerup.name == powerups[wanted].name
    seen = []
    while True:
        result = session.step(IDLE)
        w = kick.world
        seen.append((kick.struck, w.time, w.keeper_scale, w.catch_speed, w.keeper_speed_factor))
        if result is not None:
            return session, kick, result, seen


def test_big_gloves_raise_the_catch_speed_from_the_strike_for_its_duration(powerups):
    base = MatchWorld(preset="low", net=False, flags=0).catch_speed
    _, kick, _, seen = run_kick(powerups, "big_gloves")
    factor = dict(powerups["big_gloves"].effects[0].params)["factor"]
    before = [c for struck, _, _, c, _ in seen if not struck]
    after = [(t, c) for struck, t, _, c, _ in seen if struck]
    assert set(before) == {base}
    assert after[0][1] == pytest.approx(base * factor)
    assert kick.powerup_for == kick.keeper


def test_shrink_shrinks_the_keepers_body(powerups):
    _, kick, _, seen = run_kick(powerups, "shrink")
    scales = {round(s, 6) for struck, _, s, _, _ in seen if struck}
    assert 0.8 in scales
    assert kick.powerup_for == kick.kicker


def test_a_kick_with_a_power_up_replays_bit_for_bit(powerups):
    always = {"shrink": replace(powerups["shrink"], chance=1.0)}
    _, kick, result, _ = run_kick(powerups, "shrink")
    assert result.setup.powerup == "shrink"
    last, smallest = None, []
    for last in replay_kick(result.setup, result.inputs, world_factory=quick_world,
                            powerups=always):
        smallest.append(float(last.world.keeper_capsules[:, 6].min()))
    assert [float(v).hex() for v in last.world.ball_position] == result.ball_hex
    assert last.powerup_state is not None  # it was applied in the replay too
    # without the power-up the same inputs give the keeper his full size all through
    bare = replace(result.setup, powerup=None)
    full = [float(k.world.keeper_capsules[:, 6].min())
            for k in replay_kick(bare, result.inputs, world_factory=quick_world)]
    assert min(smallest) == pytest.approx(0.8 * min(full))
