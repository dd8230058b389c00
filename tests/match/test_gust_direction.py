"""Gale's gust blows the way the keeper holds as he uses it (content `towards: held`); with no
direction held, or for `towards: away`, away from the goal's centre line, the side the ball is
heading; `fixed` (the default) blows as written."""

import numpy as np
import pytest

from game.content import Effect, Power, PowerState, load_content
from game.content.effects import end_effects


class Pitch:
    """The world hooks a gust drives, and the ball it reads."""

    def __init__(self, ball_vx: float = 0.0):
        self.time = 0.0
        self.wind = np.array([1.0, 0.0, 0.0])
        self.gust = 0.0
        self.ball_velocity = np.array([ball_vx, 2.0, -25.0])
        self.ball_position = np.array([0.0, 0.11, 11.0])

    def set_wind(self, u, gust=0.0):
        self.wind = np.asarray(u, dtype=float)
        self.gust = gust


GALE = load_content().characters["gale"].power


def wind_x_after_use(power: Power, direction: float, ball_vx: float = 0.0) -> float:
    pitch = Pitch(ball_vx)
    assert PowerState(power).use(pitch, direction=direction)
    wind_x = float(pitch.wind[0])
    end_effects(pitch)
    assert pitch.wind[0] == 1.0  # the match's own wind comes back
    return wind_x


def test_gales_gust_follows_the_held_direction():
    strength = float(GALE.effects[0].param("wind")[0])
    assert strength >= 15.0
    assert wind_x_after_use(GALE, -1.0) == pytest.approx(1.0 - strength)
    assert wind_x_after_use(GALE, 1.0) == pytest.approx(1.0 + strength)
    # nothing held: away from the centre line, the way the struck ball is heading
    assert wind_x_after_use(GALE, 0.0, ball_vx=-3.0) == pytest.approx(1.0 - strength)
    assert wind_x_after_use(GALE, 0.0, ball_vx=4.0) == pytest.approx(1.0 + strength)


def gust(towards: str | None) -> Power:
    params = (("wind", [6.0, 0.0, -2.0]), ("duration", 1.0))
    if towards is not None:
        params += (("towards", towards),)
    return Power("Test gust", "", (Effect("gust", params),))


def test_an_away_gust_ignores_the_keys_and_a_fixed_one_blows_as_written():
    assert wind_x_after_use(gust("away"), 1.0, ball_vx=-2.0) == pytest.approx(-5.0)
    assert wind_x_after_use(gust(None), -1.0, ball_vx=-2.0) == pytest.approx(7.0)
    assert wind_x_after_use(gust("fixed"), -1.0) == pytest.approx(7.0)


def test_a_held_gust_in_a_match_reads_the_keepers_keys_and_replays_the_same():
    from game.input.actions import Controls
    from game.match.session import MatchSession, Side, replay_kick

    from .test_session import standin_world

    content = load_content()
    sides = (Side("A", "blitz"), Side("Gale", "gale"))
    session = MatchSession(sides, seed=2, world_factory=standin_world,
                           power_of=content.power_of)
    winds = []
    result = None
    for step in range(600):
        controls = [Controls(), Controls()]
        if step in (0, 1):
            controls[0] = Controls(frozenset({"shoot"}), frozenset({"shoot"}))
        if step == 20:
            controls[1] = Controls(frozenset({"special", "left"}), frozenset({"special"}))
        result = session.step(controls)
        winds.append(float(session.kick.world.wind[0]))
        if result is not None:
            break
    assert result.activations == [(21, 1)]
    assert winds[20] < winds[19] - 15.0  # blowing toward -x, the way Gale held
    replayed = [float(k.world.wind[0]) for k in replay_kick(
        result.setup, result.inputs, world_factory=standin_world,
        activations=result.activations, power_of=content.power_of)]
    assert replayed == winds
