"""Whole shootouts between CPU players, and the fairness of one shared screen.

Whole matches run on the ballistic stand-in world (fast, same contract); one kick runs on the
real game.physics world to show its replay is bit-identical too.
"""

import pytest

from game.input.actions import Controls
from game.match.session import MatchSession, Side, replay_kick
from game.testing import standin

standin_world = standin.world_for


IDLE = [Controls(), Controls()]


def cpu_match(seed: int, level_a="normal", level_b="normal", factory=standin_world):
    session = MatchSession((Side("A", cpu=level_a), Side("B", cpu=level_b)), seed=seed,
                           world_factory=factory)
    steps = 0
    while not session.finished:
        session.step(IDLE)
        if session.kick.phase == "done":
            session.next_kick()
        steps += 1
        assert steps < 60 * 60 * 10
    return session


def test_a_cpu_match_runs_to_a_decided_result():
    session = cpu_match(3)
    a, b = session.rules.score
    assert a != b
    assert len(session.results) == session.rules.kicks_taken >= 6
    assert all(r.outcome in ("goal", "saved", "post", "wide", "over") for r in session.results)
    assert sum(r.scored for r in session.results) == a + b


def test_same_seed_same_match():
    one, two = cpu_match(11), cpu_match(11)
    assert [r.ball_hex for r in one.results] == [r.ball_hex for r in two.results]


def test_a_recorded_kick_replays_bit_for_bit():
    session = cpu_match(5)
    for result in session.results[:3]:
        *_, kick = replay_kick(result.setup, result.inputs, world_factory=standin_world)
        assert [float(v).hex() for v in kick.world.ball_position] == result.ball_hex
        assert kick.world.outcome.kind == result.outcome


@pytest.mark.slow
def test_a_real_physics_kick_replays_bit_for_bit():
    session = MatchSession((Side("A", cpu="hard"), Side("B", cpu="hard")), seed=8, preset="low")
    result = None
    while result is None:
        result = session.step(IDLE)
    positions = []
    for kick in replay_kick(result.setup, result.inputs):
        positions.append(kick.world.ball_position.copy())
    assert [float(v).hex() for v in positions[-1]] == result.ball_hex
    assert kick.world.outcome.kind == result.outcome
    assert kick.steps == len(result.inputs) and kick.struck


def test_the_keeper_cannot_see_the_aim_before_the_strike():
    session = MatchSession((Side("A", cpu="hard"), Side("B")), seed=2,
                           world_factory=standin_world)
    kick = session.kick
    seen = []
    while kick.phase != "done":
        session.step(IDLE)
        seen.append((kick.struck, kick.public_aim))
    assert all(aim is None for struck, aim in seen if not struck)
    assert any(aim is not None for struck, aim in seen if struck)



def _kick_into_the_net(world) -> tuple[bytes, int]:
    """The whole state after a shot into the net and 90 frames of it, and how many of those
    frames kept an energy ledger."""
    import numpy as np

    from game.physics import Shot

    world.kick(Shot(28.0, 2.4, 1.6, spin=(0.0, 0.0, 0.0)))
    ledgers = 0
    for _ in range(90):
        world.step()
        ledgers += world.last_ledger is not None
    state = b"".join(np.ascontiguousarray(a).tobytes() for a in (
        world.net.positions, world.net.velocities, world.ball_position, world.keeper_capsules))
    return state, ledgers


def test_a_match_world_keeps_no_diagnostics_and_moves_as_one_that_does():
    from game.match.kick import KickSetup
    from game.match.session import default_keeper, make_world

    setup = KickSetup(index=0, kicker=0, seed=5, keeper=default_keeper(), wind=(2.0, 0.0, 0.5))
    game_world = make_world(setup)
    assert game_world.diagnostics is False
    measured = make_world(setup)
    measured.diagnostics = True  # what tools and the physics tests keep: the energy ledger
    (plain, none), (booked, kept) = _kick_into_the_net(game_world), _kick_into_the_net(measured)
    assert none == 0 and kept > 0  # the ledger was kept near the net, and only when asked
    assert plain == booked
