"""The aim model in numbers: the zone a strike chooses, no key held for any time is a certain
miss, and the risks the README names (power above 90%, holding toward the frame) are real."""

import numpy as np
import pytest

from game.match import kick as K
from game.physics.constants import BALL_RADIUS, GOAL_HALF_WIDTH, GOAL_HEIGHT, POST_RADIUS

ZONES = [(c, r) for r in (-1, 0, 1) for c in (-1, 0, 1)]
SEEDS = range(400)


def targets(zone, held, power):
    return np.array([K.shot_aim(zone, held, power, 0.0, seed).target for seed in SEEDS])


def in_zone_share(zone, held, power) -> float:
    return float(np.mean([K.zone_of(x, y) == zone for x, y in targets(zone, held, power)]))


def test_the_zones_split_the_goal_mouth_in_thirds():
    assert K.ZONE_EDGES_X[0] == -GOAL_HALF_WIDTH and K.ZONE_EDGES_X[-1] == GOAL_HALF_WIDTH
    assert K.ZONE_EDGES_Y[-1] == GOAL_HEIGHT
    assert np.diff(K.ZONE_EDGES_X) == pytest.approx([2 * GOAL_HALF_WIDTH / 3] * 3, abs=0.01)
    assert K.zone_of(-3.0, 0.3) == (-1, -1) and K.zone_of(0.2, 1.2) == (0, 0)
    assert K.zone_of(3.0, 2.0) == (1, 1)
    assert K.zone_of(3.6, 1.0) is None  # the ball would touch the post
    assert K.zone_of(0.0, 2.4) is None  # or the bar


@pytest.mark.parametrize("zone", ZONES)
def test_no_hold_of_any_length_aims_onto_the_frame(zone):
    """The aim point itself never reaches the post or the bar, however long a key is held."""
    for held in (0.0, 0.5, 1.0, 5.0, 60.0):
        x, y = K.zone_point(zone, (held, held))
        assert abs(x) <= GOAL_HALF_WIDTH - BALL_RADIUS - 0.2
        assert y <= GOAL_HEIGHT - BALL_RADIUS - 0.1
        assert K.zone_of(x, y) == zone
    # the deepest aim, held for a minute, still lands in the zone more often than not
    assert in_zone_share(zone, (60.0, 60.0), 0.9) > 0.6


@pytest.mark.parametrize("zone", ZONES)
def test_a_strike_at_or_under_90_percent_lands_in_its_zone(zone):
    for power in (0.3, 0.6, 0.9):
        assert in_zone_share(zone, (K.RUNUP_TIME, K.RUNUP_TIME), power) >= 0.95


def test_power_above_90_percent_and_a_long_hold_are_the_risks():
    top_corner = (1, 1)
    readme = (K.RUNUP_TIME, K.RUNUP_TIME)
    safe = in_zone_share(top_corner, readme, 0.85)
    overhit = in_zone_share(top_corner, readme, 1.0)
    deep = in_zone_share(top_corner, (2.0, 2.0), 0.85)
    assert safe > 0.95
    assert 0.2 < overhit < 0.8  # full power: often over the bar, never certainly
    assert 0.5 < deep < 0.9  # held to the edge: the frame is near
    over = targets(top_corner, readme, 1.0)[:, 1]
    assert np.mean(over > GOAL_HEIGHT - BALL_RADIUS) > 0.2
    # the edge point is harder to save: further from the keeper in the middle
    assert K.zone_point(top_corner, (2.0, 2.0))[0] > K.zone_point(top_corner, readme)[0] + 0.3
    assert GOAL_HALF_WIDTH + POST_RADIUS > K.ZONE_EDGE_X


def test_spin_bends_the_path_but_not_the_target():
    plain = K.shot_aim((1, 0), (0.6, 0.6), 0.7, 0.0, 5)
    curled = K.shot_aim((1, 0), (0.6, 0.6), 0.7, 1.0, 5)
    assert curled.target == plain.target
    assert curled.launch[0] < plain.launch[0] - 0.3  # launched inside, curling out onto it


def test_the_spread_is_drawn_from_the_kicks_seed():
    a = K.shot_aim((-1, -1), (0.6, 0.6), 0.7, 0.0, 11)
    assert a == K.shot_aim((-1, -1), (0.6, 0.6), 0.7, 0.0, 11)
    assert a.target != K.shot_aim((-1, -1), (0.6, 0.6), 0.7, 0.0, 12).target
