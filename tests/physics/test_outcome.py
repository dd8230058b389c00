"""The outcome waits for the ball: a goal at the crossing, anything else once the ball is done.

Balls are rolled along the ground so they come to rest at a chosen distance from the point where
the whole ball is over the line (centre at z = line back - r); the starting speed is found by
bisection on the world itself, so the stopping point is exact to well under a millimetre.
"""

from __future__ import annotations

import numpy as np
import pytest

from game.physics import FRAME_DT, MatchWorld, Shot
from game.physics.constants import BALL_RADIUS, GOAL_LINE_BACK
from game.physics.referee import STOP_SPEED
from game.sim.__main__ import run_shot

OVER = GOAL_LINE_BACK - BALL_RADIUS  # ball centre at this z: the whole ball is over the line
START_Z = 0.6


@pytest.fixture(scope="module")
def world() -> MatchWorld:
    return MatchWorld(net=False, flags=0, goalkeeper=False)


def roll(world: MatchWorld, speed: float, x: float = 0.0, watch=None) -> float:
    """Roll the ball toward the goal from START_Z at `speed` until it is decided and settled;
    returns where it came to rest (z)."""
    world.reset()
    world.place_ball((x, BALL_RADIUS, START_Z), (0.0, 0.0, -speed))
    for _ in range(int(12 / FRAME_DT)):
        world.step()
        if watch is not None:
            watch(world)
        if world.settled and np.linalg.norm(world.ball_velocity) == 0.0:
            break
    return float(world.ball_position[2])


def speed_to_stop_at(world: MatchWorld, z: float) -> float:
    lo, hi = 0.1, 3.0  # stops in front of START_Z - 0.01 .. far behind the line
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        if roll(world, mid) > z:
            lo = mid
        else:
            hi = mid
    return hi


@pytest.mark.parametrize("offset, kind", [(-0.01, "goal"), (0.01, "saved")])
def test_a_ball_that_stops_just_over_or_just_short_of_the_line(world, offset, kind):
    target = OVER + offset
    speed = speed_to_stop_at(world, target)
    seen = []

    def watch(w: MatchWorld) -> None:
        seen.append((w.time, w.outcome, float(w.ball_position[2]),
                     float(np.linalg.norm(w.ball_velocity))))

    rest = roll(world, speed, watch=watch)
    assert rest == pytest.approx(target, abs=1e-3)
    assert world.outcome.kind == kind
    first = next(i for i, s in enumerate(seen) if s[1] is not None)
    # once set it never changes
    assert all(s[1] == seen[first][1] for s in seen[first:])
    if kind == "goal":
        # decided the frame the whole ball is over the line, while it still rolls
        assert seen[first][2] < OVER <= seen[first - 1][2]
        assert seen[first][3] > STOP_SPEED
    else:
        # nothing is said while the ball still moves: it is decided when it has stopped
        assert world.outcome.detail == "stopped short"
        assert all(s[1] is None for s in seen if s[3] >= STOP_SPEED)
        assert seen[first][3] < STOP_SPEED and seen[first - 1][3] < STOP_SPEED


def test_a_ball_stopping_over_the_line_outside_the_posts_is_wide(world):
    roll(world, speed_to_stop_at(world, OVER - 0.01), x=3.9)
    assert world.outcome.kind == "wide"


def test_a_slow_roller_that_just_reaches_the_line_is_a_goal():
    """The issue's case: it used to time out at 6 s, 4 cm short, and be called stopped short."""
    result = run_shot(Shot(6.28, 2.5, 0.11), seconds=12)
    assert result["ball_final_position"][2] < OVER
    assert result["outcome"] == "goal"


def test_a_ball_leaving_the_goal_area_untouched_is_wide(world):
    world.reset()
    world.place_ball((5.0, BALL_RADIUS, 2.0), (8.0, 0.0, 0.0))
    while world.outcome is None:
        world.step()
    assert world.outcome.kind == "wide" and world.outcome.detail == "wide right"
    assert abs(world.ball_position[0]) > 9.16 - 8.0 * FRAME_DT


def test_settled_counts_from_the_decision(world):
    """A parried ball is decided late (its outcome time is the touch): the banner still shows
    for settle_after before the kick is over."""
    w = MatchWorld(flags=0)
    w.kick(Shot(25.0, 0.0, 1.3))
    decided = None
    while not w.settled:
        w.step()
        if decided is None and w.outcome is not None:
            decided = w.time
    assert w.outcome.detail == "parried"
    assert w.time - decided == pytest.approx(w.preset.settle_after, abs=FRAME_DT + 1e-9)
