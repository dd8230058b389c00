"""A net at rest sleeps and costs nothing, and wakes in time for every shot.

Tolerance for "nearly the same ball path" with sleeping on and off: the flight up to the net is
bit-identical (a sleeping net is not in the kernel, the ball's substeps are the same), the
outcome and its time are identical, and over the first 0.05 s of the impact the ball stays
within 8 cm (measured before issue 15's taut rule: 0.65 cm for 45 m/s into the top corner, 0.01
cm for the others; with it, whose switch from the held masses to the frame turns on a mass's
distance to its pin: 3.2 cm for the top corner, 6.2 cm for 25 m/s at (-2.5, 0.5); 0.2 s into
the impact the top-corner ball was 38 cm off before the rule). After that the paths may
part: the ball in the net is sensitive to the net's state (nudging an awake net's nodes by 1 mm
at random puts the top-corner ball 3.2 m elsewhere 0.2 s later, by 0.1 mm 12.5 cm; the sleeping
net differs from the awake one by at most 2.7 mm), so the later path is not compared.
"""

from __future__ import annotations

import numpy as np
import pytest

from game.physics import Shot
from game.physics.scene_world import compose_world, scene_work
from game.scene_files import load_scenes

MATCH = load_scenes().get("match")
SETTLE = 60  # frames before the kick: the calm net falls asleep after 0.5 s
IMPACT_FRAMES = 3  # 0.05 s
PATH_TOLERANCE = 0.08  # m


def kick(sleeping: bool, shot: Shot, dive: str | None = None, frames: int = 260):
    world = compose_world(MATCH.with_changes(sleeping=sleeping))
    for _ in range(SETTLE):
        world.step()
    was_asleep = world.schedule.asleep("net") if sleeping else False
    if dive:
        world.keeper_dive(dive)
    world.kick(shot)
    path, woke, contact = [], None, None
    for frame in range(frames):
        world.step()
        path.append(world.ball_position)
        if sleeping and woke is None and not world.schedule.asleep("net"):
            woke = frame
        if contact is None and world.frame_stats["contact_substeps"] > 0:
            contact = frame
    return world, np.array(path), was_asleep, woke, contact


def test_a_calm_net_falls_asleep_and_then_costs_nothing():
    world = compose_world(MATCH)
    asleep_at = None
    for frame in range(60):
        world.step()
        if asleep_at is None and world.schedule.asleep("net"):
            asleep_at = frame
    assert asleep_at is not None and 29 <= asleep_at <= 40  # 0.5 s of slow nodes, then asleep
    before = scene_work(world)["net"]
    for _ in range(60):
        world.step()
    assert scene_work(world)["net"] == before
    assert world.schedule.clocks["net"].speed < 0.04


SHOTS = [
    (Shot(45.0, 3.2, 2.2), None, "goal"),  # top corner at full power
    (Shot(45.0, 1.8, 1.9), None, "goal"),  # over the keeper into the back net
    (Shot(25.0, -2.5, 0.5), None, "goal"),
    (Shot(8.0, 1.0, 0.3), None, "goal"),  # a slow roller
    (Shot(20.0, -2.0, 1.0), "left", "saved"),
    (Shot(30.0, 5.0, 1.0), None, "wide"),
]


@pytest.mark.parametrize("shot,dive,kind", SHOTS)
def test_a_sleeping_net_wakes_before_the_ball_and_the_shot_ends_the_same(shot, dive, kind):
    on, path_on, was_asleep, woke, contact_on = kick(True, shot, dive)
    off, path_off, _, _, contact_off = kick(False, shot, dive)
    assert was_asleep
    assert on.outcome.kind == off.outcome.kind == kind
    assert on.outcome.time == off.outcome.time
    assert contact_on == contact_off
    if contact_on is None:  # never touched the net: the whole path is bit-identical
        assert np.array_equal(path_on, path_off)
        return
    assert woke is not None and woke < contact_on  # awake a whole frame (or more) early
    assert on.schedule.clocks["net"].woke_by == "ball"
    assert np.array_equal(path_on[:contact_on], path_off[:contact_on])
    impact = slice(contact_on, contact_on + IMPACT_FRAMES)
    gap = float(np.linalg.norm(path_on[impact] - path_off[impact], axis=1).max())
    assert gap < PATH_TOLERANCE


def test_a_net_holding_a_ball_at_rest_stays_awake():
    world = compose_world(MATCH)
    for _ in range(SETTLE):
        world.step()
    world.place_ball((0.5, 0.4, -1.0))  # dropped into the goal, it settles against the net
    for _ in range(180):
        world.step()
    assert not world.schedule.asleep("net")
    pos = world.ball_position
    assert pos[2] < 0.0 and pos[2] > -1.6  # still inside the goal, not through the net


def test_a_wind_change_wakes_a_sleeping_net():
    world = compose_world(MATCH)
    for _ in range(SETTLE):
        world.step()
    assert world.schedule.asleep("net")
    steps = world.component_steps["net"]
    world.set_wind((3.0, 0.0, 0.0))
    world.step()
    assert not world.schedule.asleep("net")
    assert world.schedule.clocks["net"].woke_by == "wind"
    assert world.component_steps["net"] > steps


def test_a_power_on_the_keeper_wakes_the_cloths():
    world = compose_world(MATCH)
    for _ in range(SETTLE):
        world.step()
    world.keeper_scale = 1.3  # what a "grow" power does
    world.step()
    assert {world.schedule.clocks[c.name].woke_by for c in world.cloths} == {"power"}

