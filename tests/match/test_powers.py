"""A keeper's special power from the content files, on the special key, replayed exactly."""

from game.content import load_content
from game.input.actions import Controls
from game.match.session import MatchSession, Side, replay_kick

from .test_session import standin_world

CONTENT = load_content()
power_of = CONTENT.power_of


def titan_keeps():
    titan = CONTENT.characters["titan"]
    sides = (Side("Kicker", "blitz"), Side("Titan", "titan", keeper=titan.keeper_numbers()))
    return MatchSession(sides, seed=3, world_factory=standin_world, power_of=power_of)


def special():
    return Controls(frozenset({"special"}), frozenset({"special"}))


def test_the_keeper_grows_on_the_special_key_and_only_while_keeping():
    session = titan_keeps()
    kick = session.kick
    assert kick.keeper == 1
    session.step([Controls(), special()])
    assert kick.world.keeper_scale == 1.1 and kick.activations == [(1, 1)]
    session.step([special(), Controls()])  # the kicker's special does nothing
    assert kick.activations == [(1, 1)]
    assert session.powers[1].uses_left == 1


def test_a_power_is_limited_per_match_across_kicks():
    session = titan_keeps()
    used = 0
    while not session.finished and session.rules.kicks_taken < 6:
        kick = session.kick
        controls = [Controls(), Controls()]
        controls[kick.keeper] = special()
        controls[kick.kicker] = Controls(frozenset({"shoot"}), frozenset({"shoot"}))
        while kick.phase != "done":
            session.step(controls)
            controls[kick.keeper] = Controls()
        used += sum(1 for _, side in kick.activations if side == 1)
        session.next_kick()
    assert used == 2  # Colossus: two uses a match, though Titan pressed special in three kicks


def test_a_replayed_kick_starts_the_power_where_it_started():
    session = titan_keeps()
    result = None
    live = []
    for step in range(400):
        controls = [Controls(), special() if step == 30 else Controls()]
        if step in (0, 1):
            controls[0] = Controls(frozenset({"shoot"}), frozenset({"shoot"}))
        result = session.step(controls)
        live.append(session.kick.world.keeper_scale)
        if result is not None:
            break
    assert result.activations == [(31, 1)]
    replayed = [k.world.keeper_scale for k in replay_kick(
        result.setup, result.inputs, world_factory=standin_world,
        activations=result.activations, power_of=power_of)]
    assert replayed == live and replayed[29] == 1.0 and replayed[30] == 1.1
    *_, kick = replay_kick(result.setup, result.inputs, world_factory=standin_world,
                           activations=result.activations, power_of=power_of)
    assert [float(v).hex() for v in kick.world.ball_position] == result.ball_hex
