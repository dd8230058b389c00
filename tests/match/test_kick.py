"""One kick's phases from the players' side: the meter, the strike, when the keeper may dive."""

import numpy as np
import pytest

from game.input.actions import Controls
from game.match import kick as K
from game.match.cpu import LEVELS, CpuKeeper, CpuKicker
from game.match.session import default_keeper, start_kick
from game.physics import Shot

from .test_session import standin_world

IDLE = Controls()


def press(*actions, held=()):
    return Controls(frozenset(actions) | frozenset(held), frozenset(actions))


def new_kick():
    return start_kick(K.KickSetup(index=0, kicker=0, seed=1, keeper=default_keeper()),
                      standin_world)


def test_the_meter_runs_up_then_back_down():
    assert K.meter(0.0) == 0.0
    assert K.meter(K.METER_PERIOD / 2) == pytest.approx(0.5)
    assert K.meter(K.METER_PERIOD) == pytest.approx(1.0)
    assert K.meter(1.5 * K.METER_PERIOD) == pytest.approx(0.5)
    assert K.meter(2 * K.METER_PERIOD) == pytest.approx(0.0)


def run(kick, kicker_controls, keeper_controls=IDLE, steps=1):
    for _ in range(steps):
        kick.step((kicker_controls, keeper_controls), Shot)


def test_two_presses_set_the_power_and_the_run_up_ends_in_the_strike():
    kick = new_kick()
    run(kick, press("shoot"))
    assert kick.phase == "power"
    run(kick, IDLE, steps=29)  # half a second of meter
    run(kick, press("shoot"))
    assert kick.phase == "runup" and kick.locked_power == pytest.approx(0.5)
    run(kick, IDLE, steps=36)
    assert kick.phase == "flight" and kick.struck
    assert kick.shot.speed == pytest.approx(K.SPEED_MIN + 0.5 * (K.SPEED_MAX - K.SPEED_MIN))


def test_the_keeper_cannot_dive_before_the_run_up():
    kick = new_kick()
    run(kick, IDLE, press("shoot", held=("left",)), steps=10)
    assert not kick.dived and kick.world.dive_kind is None
    run(kick, press("shoot"))
    run(kick, press("shoot"))  # meter stopped at once: the run-up starts
    assert kick.phase == "runup"
    run(kick, IDLE, press("shoot", held=("left",)))
    assert kick.dived and kick.world.dive_kind == "left"
    run(kick, IDLE, press("shoot", held=("right",)))
    assert kick.world.dive_kind == "left"  # once per kick


def test_the_direction_held_at_the_strike_chooses_the_zone_and_stays_hidden_until_then():
    kick = new_kick()
    run(kick, press("shoot"))
    run(kick, IDLE, steps=44)
    run(kick, press("shoot"))  # about 75% power
    run(kick, Controls(frozenset({"left", "up"})), steps=30)
    assert kick.public_aim is None and kick.aim == [-1, 1]
    run(kick, Controls(frozenset({"right", "down"})), steps=10)  # changed his mind late
    assert kick.struck
    x, y = kick.public_aim
    assert K.zone_of(x, y) == (1, -1)  # low right: the keys held at the strike
    assert kick.held[0] == pytest.approx(6 / 60)  # held since the change of mind


def test_cpu_kickers_get_more_precise_and_braver_with_the_level():
    spread = {}
    for level in LEVELS:
        kickers = [CpuKicker(level, seed) for seed in range(300)]
        corners = np.mean([k.zone[0] != 0 for k in kickers])
        power_sd = np.std([k.power for k in kickers])
        spread[level] = (corners, power_sd, np.mean([k.hold for k in kickers]))
    assert spread["easy"][0] < spread["normal"][0] < spread["hard"][0]
    assert spread["easy"][1] > spread["normal"][1] > spread["hard"][1]
    assert spread["easy"][2] < spread["normal"][2] < spread["hard"][2]  # nearer the frame


def test_a_reading_cpu_keeper_dives_toward_where_the_ball_crosses():
    kick = new_kick()
    keeper = CpuKeeper("hard", 3)
    keeper.guesses = False
    kick.phase, kick.phase_time = "flight", 0.1
    controls = keeper.controls(kick, np.array([0.0, 0.3, 9.0]), np.array([6.0, 2.0, -25.0]))
    assert "shoot" in controls.pressed and "right" in controls.held
    controls = keeper.controls(kick, np.array([0.0, 0.3, 9.0]), np.array([-6.0, 2.0, -25.0]))
    assert "left" in controls.held
