"""The line that tells the acting player what to press names that player's own keys, follows a
rebinding, and stays away from a CPU side. Dummy driver."""

from __future__ import annotations

from game.input.actions import Controls
from tests.play.helpers import make_app

IDLE = [Controls(), Controls()]


def match_of(app, cpu=(None, None)):
    from game.states.match import MatchState

    a, b = app.roster[0], app.roster[1]
    sides = (a.side("A", cpu[0]), b.side("B", cpu[1]))
    return MatchState(app, sides, picks=(a, b), seed=3)


def run_to(match, phase: str, limit: int = 2000) -> None:
    """Step the session with the kicker pressing shoot each frame until `phase`."""
    shoot = Controls(pressed=frozenset({"shoot"}))
    for _ in range(limit):
        kick = match.session.kick
        if kick.phase == phase:
            return
        controls = list(IDLE)
        controls[kick.kicker] = shoot if kick.phase in ("aim", "power") else Controls()
        match.session.step(controls)
    raise AssertionError(f"never reached {phase}: {match.session.kick.phase}")


def test_the_kicker_is_told_his_own_keys_while_aiming(tmp_path):
    app = make_app(tmp_path)
    match = match_of(app)
    kick = match.session.kick
    assert kick.phase == "aim"
    message = match.hud().message
    side = kick.kicker
    keys = (("W/A/S/D", "Q/E", "Left\u00a0Shift: power") if side == 0
            else ("arrows", "[/]", "Right\u00a0Shift: power"))
    assert message.startswith(f"{match.sides[side].name}: ")
    for word in keys:
        assert word in message, (word, message)


def test_the_keeper_is_told_to_dive_with_his_shoot_key_in_the_run_up(tmp_path):
    app = make_app(tmp_path)
    match = match_of(app)
    run_to(match, "runup")
    kick = match.session.kick
    shoot = "Left\u00a0Shift" if kick.keeper == 0 else "Right\u00a0Shift"
    assert match.hud().message == f"{match.sides[kick.keeper].name}: dive: direction + {shoot}"


def test_a_rebound_key_is_the_one_named(tmp_path):
    app = make_app(tmp_path)
    match = match_of(app)
    player = ("player1", "player2")[match.session.kick.kicker]
    app.settings = app.settings.replace(**{f"controls__{player}__shoot": "space"})
    assert "Space: power" in match.hud().message


def test_a_cpu_kicker_gets_no_hint_and_its_human_keeper_does(tmp_path):
    app = make_app(tmp_path)
    match = match_of(app, cpu=("normal", "normal"))
    assert match.hud().message == ""
    human = match_of(app, cpu=(None, None))
    assert human.hud().message != ""
