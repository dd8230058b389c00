"""Powers in a match (on a fake world with exactly MatchWorld's hooks): each effect changes what it
should for exactly its duration in the world's clock, then the world is as it was; a power is
refused past its limit.
"""

from __future__ import annotations

import pytest
from content_helpers import FakeWorld

from game.content import EFFECT_TYPES, Effect, Power, PowerState, end_effects, load_content


@pytest.fixture(scope="module")
def shipped():
    return load_content().characters


def run(world: FakeWorld, state: PowerState, frames: int, use_at: int | None = None,
        watch: str = "ball_time_scale") -> list:
    """Step the world; the hook's value seen by each step (update and use come before step)."""
    seen = []
    for frame in range(frames):
        state.update(world)
        if frame == use_at:
            assert state.use(world)
        seen.append(getattr(world, watch))
        world.step()
    return seen


def power(kind: str, uses: int | None = 1, cooldown: float = 0.0, **params) -> Power:
    return Power("test", "", (Effect(kind, tuple(sorted(params.items()))),), uses, cooldown)


def test_the_shipped_powers_use_each_effect_type(shipped):
    kinds = {c.id: [e.kind for e in c.power.effects] for c in shipped.values()}
    assert kinds == {"titan": ["grow"], "blitz": ["speed_burst"], "frost": ["slow_ball"],
                     "gale": ["gust"], "velcro": ["sticky_gloves"]}


def test_frost_slows_the_ball_for_exactly_its_duration(world, shipped):
    frost = shipped["frost"].power
    seen = run(world, PowerState(frost), frames=120, use_at=30)
    slowed = [i for i, scale in enumerate(seen) if scale != 1.0]
    assert frost.effects[0].param("factor") == 0.6
    assert frost.effects[0].duration == 0.5
    assert slowed == list(range(30, 30 + 30))  # 0.5 s = 30 frames of 1/60 s, from the use on
    assert {seen[i] for i in slowed} == {0.6}
    assert seen[-1] == 1.0


def test_a_slowed_ball_travels_less_by_exactly_the_slowed_time(world, shipped):
    start = world.ball_position[2]
    run(world, PowerState(shipped["frost"].power), frames=120, use_at=30)
    travelled = start - world.ball_position[2]
    # 20 m/s for (2 s - 0.5 s) plus 20 * 0.6 m/s for 0.5 s
    assert travelled == pytest.approx(20 * (2.0 - 0.5) + 20 * 0.6 * 0.5, abs=1e-9)


def test_titan_grows_then_is_his_own_size_again(world, shipped):
    seen = run(world, PowerState(shipped["titan"].power), 260, use_at=60, watch="keeper_scale")
    grown = [i for i, s in enumerate(seen) if s != 1.0]
    assert grown == list(range(60, 60 + 180))  # 3 s
    assert seen[60] == 1.1
    assert world.keeper_scale == 1.0  # exactly, not 1.1 / 1.1


def test_blitz_speed_burst(world, shipped):
    seen = run(world, PowerState(shipped["blitz"].power), 200, use_at=10,
               watch="keeper_speed_factor")
    assert seen[9] == 1.0 and seen[10] == 1.8 and seen[10 + 149] == 1.8
    assert seen[10 + 150] == 1.0  # 2.5 s


def test_velcro_sticky_gloves_raise_the_catch_speed(world, shipped):
    seen = run(world, PowerState(shipped["velcro"].power), 300, use_at=0, watch="catch_speed")
    assert seen[0] == 6.0 * 4.0
    assert seen[239] == 24.0 and seen[240] == 6.0  # 4 s


def test_gale_gust_adds_to_the_wind_and_gives_it_back(world, shipped):
    seen = run(world, PowerState(shipped["gale"].power), 120, use_at=6, watch="wind")
    assert seen[5] == (1.0, 0.0, 0.5)
    assert seen[6] == (21.0, 0.0, 0.5)  # no side held, the ball straight: as written
    assert world.gust == 0.25
    assert seen[6 + 89] == (21.0, 0.0, 0.5) and seen[6 + 90] == (1.0, 0.0, 0.5)  # 1.5 s


def test_a_power_cannot_be_used_past_its_uses(world, shipped):
    titan = PowerState(shipped["titan"].power)  # 2 uses per match, 3 s each
    used = []
    for _ in range(20 * 60):
        titan.update(world)
        used.append(titan.use(world))
        world.step()
    assert used.count(True) == 2
    assert titan.uses_left == 0
    assert titan.why_not(world) == "no uses left"
    assert world.keeper_scale == 1.0


def test_a_cooldown_spaces_uses_in_play_time_across_kicks(world, shipped):
    blitz = PowerState(shipped["blitz"].power)  # 25 s cooldown, 2.5 s burst
    assert blitz.use(world)
    assert not blitz.use(world)
    assert blitz.why_not(world) == "already on"
    for kick in range(4):  # four 5 s kicks; each kick's world clock starts at 0 again
        world.reset()
        for _ in range(300):
            blitz.update(world)
            world.step()
        assert blitz.why_not(world) == f"ready in {25.0 - 5.0 * (kick + 1):.1f} s"
    world.reset()
    for _ in range(300):
        blitz.update(world)
        world.step()
    assert blitz.can_use(world)
    assert blitz.use(world)
    assert blitz.uses_left is None


def test_the_other_players_update_also_ends_a_kick(world, shipped):
    titan, gale = PowerState(shipped["titan"].power), PowerState(shipped["gale"].power)
    world.time = 4.0
    assert titan.use(world)
    world.reset()
    gale.update(world)  # the board is the world's: any power's update sees the new kick
    assert world.keeper_scale == 1.0
    assert not titan.is_active(world)


def test_a_new_kick_ends_running_effects(world, shipped):
    titan = PowerState(shipped["titan"].power)
    world.time = 2.0
    titan.use(world)
    assert world.keeper_scale == 1.1
    world.reset()  # the clock goes back to 0: a new kick
    titan.update(world)
    assert world.keeper_scale == 1.0
    assert not titan.is_active(world)


def test_overlapping_effects_combine_and_end_on_the_exact_baseline(world):
    first = PowerState(power("grow", scale=1.3, duration=1.0))
    second = PowerState(power("grow", scale=0.7, duration=1.0))
    first.use(world)
    for _ in range(30):
        first.update(world)
        world.step()
    second.use(world)
    assert world.keeper_scale == pytest.approx(1.3 * 0.7)
    for _ in range(30):  # the first ends while the second runs on
        second.update(world)
        world.step()
    second.update(world)
    assert world.keeper_scale == 0.7
    for _ in range(30):
        second.update(world)
        world.step()
    second.update(world)
    assert world.keeper_scale == 1.0


def test_end_effects_restores_every_hook(world, shipped):
    for character in shipped.values():
        PowerState(character.power).use(world)
    assert world.keeper_scale != 1.0 and world.catch_speed != 6.0 and world.wind[0] != 1.0
    end_effects(world)
    assert (world.keeper_scale, world.keeper_speed_factor, world.ball_time_scale,
            world.catch_speed, world.wind, world.gust) == (1.0, 1.0, 1.0, 6.0,
                                                                 (1.0, 0.0, 0.5), 0.25)


def test_a_powerup_is_a_one_use_power(world):
    gloves = load_content().powerups["big_gloves"].power()
    state = PowerState(gloves)
    assert state.use(world)
    assert world.catch_speed == 6.0 * 1.6
    end_effects(world)
    assert not state.use(world)
    assert world.catch_speed == 6.0


def test_a_new_match_gives_the_uses_back(world, shipped):
    frost = PowerState(shipped["frost"].power)
    for _ in range(2):
        assert frost.use(world)
        end_effects(world)
    assert not frost.use(world)
    frost.new_match()
    assert frost.use(world)


def test_the_five_effect_types_a_modder_composes():
    assert set(EFFECT_TYPES) == {"grow", "speed_burst", "slow_ball", "gust", "sticky_gloves"}
