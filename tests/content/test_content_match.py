"""The shipped powers in a real match world (game.physics.MatchWorld): each effect changes what it
should, for exactly its time, and a power is refused past its limit.

Each story runs a powered world beside an unpowered twin in lockstep, so what the power changed
is measured against the same kick without it. The net and flags are left out (net=False,
flags=0): the powers act on the keeper, the ball and the wind, and this keeps the tests quick.
"""

from __future__ import annotations

import numpy as np
import pytest

from game.content import PowerState, load_content
from game.content.schema import CHARACTER_FIELDS
from game.physics import FRAME_DT, KeeperSpec, MatchWorld, Shot
from game.physics.keeper import RANGES


@pytest.fixture(scope="module")
def characters():
    return load_content().characters


def world_for(character, **options) -> MatchWorld:
    keeper = KeeperSpec(**character.keeper_numbers())
    return MatchWorld(preset="low", keeper=keeper, net=False, flags=0, **options)


def test_every_shipped_character_builds_a_keeper(characters):
    for character in characters.values():
        world = world_for(character)
        world.step()
        assert world.keeper.spec == KeeperSpec(**character.keeper_numbers())


def test_the_schema_ranges_are_the_physics_ranges():
    top = {f.name: f for f in CHARACTER_FIELDS}
    declared = {f.name: (f.minimum, f.maximum) for f in top["body"].fields + top["stats"].fields}
    assert declared == RANGES


def test_titan_is_larger_for_exactly_three_seconds(characters):
    titan = characters["titan"]
    plain, grown = world_for(titan), world_for(titan)
    power = PowerState(titan.power)
    ratio, same = [], []
    for frame in range(300):
        power.update(grown)
        if frame == 30:
            assert power.use(grown)
        plain.step()
        grown.step()
        ratio.append(grown.keeper_capsules[:, 6].max() / plain.keeper_capsules[:, 6].max())
        same.append(np.array_equal(grown.keeper_capsules, plain.keeper_capsules))
    big = [i for i, r in enumerate(ratio) if r > 1.0]
    assert big == list(range(30, 30 + 180))
    assert ratio[30] == pytest.approx(1.1, rel=1e-12)
    head_top = grown.keeper_capsules[0, 1] + grown.keeper_capsules[0, 6]
    assert all(same[:30]) and all(same[210:])  # then exactly the same keeper as the twin's
    assert not any(same[30:210])
    assert head_top == plain.keeper_capsules[0, 1] + plain.keeper_capsules[0, 6]


def test_frost_slows_the_ball_for_exactly_half_a_second(characters):
    frost = characters["frost"]
    world = world_for(frost)
    power = PowerState(frost.power)
    world.kick(Shot(20.0, 2.5, 1.5))
    travel, started, ended = [], None, None
    for frame in range(60):
        power.update(world)
        if frame == 6:
            assert power.use(world)
            started = world.time
        if world.ball_time_scale == 1.0 and started is not None and ended is None:
            ended = world.time
        before = world.ball_position.copy()
        world.step()
        travel.append(float(np.linalg.norm(world.ball_position - before)))
    slowed = [i for i, d in enumerate(travel) if d < 0.25]  # full speed moves ~0.33 m a frame
    assert slowed == list(range(6, 6 + 30))
    assert ended - started == pytest.approx(0.5, abs=1e-9)
    assert travel[6] / travel[5] == pytest.approx(0.6, abs=0.02)


def test_gale_gust_changes_the_wind_and_the_shot(characters):
    gale = characters["gale"]
    calm, windy = world_for(gale, wind=(1.0, 0.0, 0.0)), world_for(gale, wind=(1.0, 0.0, 0.0))
    power = PowerState(gale.power)
    for world in (calm, windy):
        world.kick(Shot(20.0, 2.0, 1.5))
    assert power.use(windy)
    # no side held: away from the centre line, the way the ball heads (+x)
    assert list(windy.wind) == [21.0, 0.0, 0.0] and windy.gust == 0.3
    for _ in range(30):
        power.update(windy)
        calm.step()
        windy.step()
    assert windy.ball_position[0] - calm.ball_position[0] > 0.2  # blown toward +x
    for _ in range(60):  # 90 frames = 1.5 s after the use: the update before frame 91 ends it
        power.update(windy)
        windy.step()
    assert list(windy.wind) == [21.0, 0.0, 0.0]
    power.update(windy)
    assert list(windy.wind) == [1.0, 0.0, 0.0] and windy.gust == 0.0


def test_blitz_covers_more_ground(characters):
    blitz = characters["blitz"]
    plain, quick = world_for(blitz), world_for(blitz)
    power = PowerState(blitz.power)
    assert power.use(quick)
    for _ in range(15):
        power.update(quick)
        for world in (plain, quick):
            world.keeper_move(1.0)
            world.step()
    plain_x, quick_x = plain.keeper_capsules[1, 0], quick.keeper_capsules[1, 0]
    assert plain_x > 0.5
    assert quick_x / plain_x == pytest.approx(1.8, rel=0.02)


def test_velcro_holds_a_shot_that_a_plain_keeper_parries(characters):
    velcro = characters["velcro"]
    outcomes = []
    for use_power in (False, True):
        world = world_for(velcro)
        power = PowerState(velcro.power)
        world.kick(Shot(22.0, 0.0, 1.1))
        if use_power:
            assert power.use(world)
        for _ in range(240):
            power.update(world)
            world.step()
            if world.settled:
                break
        outcomes.append((world.outcome.kind, world.outcome.detail))
    assert outcomes == [("saved", "parried"), ("saved", "caught")]


def test_titan_cannot_grow_a_third_time_in_a_match(characters):
    titan = characters["titan"]  # 2 uses per match
    world = world_for(titan)
    power = PowerState(titan.power)
    grown_in_kick = []
    for _kick in range(3):
        world.reset()
        used = power.use(world)
        world.step()
        grown_in_kick.append((used, world.keeper_scale))
        for _ in range(int(4.0 / FRAME_DT)):
            power.update(world)
            world.step()
    assert grown_in_kick == [(True, 1.1), (True, 1.1), (False, 1.0)]
    assert power.why_not(world) == "no uses left"
