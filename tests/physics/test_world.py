"""MatchWorld as the match code sees it: the contract, outcomes, keeper, curl, determinism."""

from __future__ import annotations

import hashlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from game.physics import FRAME_DT, KeeperSpec, MatchWorld, Outcome, Shot
from game.physics import kernels as K
from game.physics.constants import (
    AIR_DENSITY,
    BALL_AREA,
    BALL_MASS,
    BALL_RADIUS,
    NET_GROUND_TIE,
)
from game.physics.keeper import PART_NAMES

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def world() -> MatchWorld:
    return MatchWorld(flags=2)


def run_kick(world: MatchWorld, shot: Shot, dive: str | None = None) -> list:
    world.reset()
    world.kick(shot)
    if dive:
        world.keeper_dive(dive)
    events = []
    while not world.settled:
        world.step()
        events += world.events
    return events


def test_the_contract_shapes_and_types(world):
    world.reset()
    assert np.allclose(world.ball_position, (0.0, BALL_RADIUS, 11.0))
    net = world.net
    assert net.positions.dtype == np.float64 and net.positions.shape[1] == 3
    assert net.triangles.dtype == np.int32 and net.triangles.max() < len(net.positions)
    assert len(world.flags) == 2
    for flag in world.flags:
        assert flag.uvs.dtype == np.float32 and flag.uvs.shape == (len(flag.positions), 2)
        assert flag.uvs.min() == 0.0 and flag.uvs.max() == 1.0
    caps = world.keeper_capsules
    assert caps.shape == (len(PART_NAMES), 7) and world.keeper_part_names == PART_NAMES
    assert world.keeper_state == "stand"
    assert world.outcome is None and not world.settled
    view = world.net.positions  # the renderer keeps this view: it must stay live
    world.kick(Shot(25.0, 1.0, 1.0))
    for _ in range(40):
        world.step()
    assert view is world.net.positions and np.shares_memory(view, world.net.positions)
    assert world.time == pytest.approx(40 * FRAME_DT)
    assert world.ball_orientation.shape == (3, 3)
    assert np.allclose(world.ball_orientation @ world.ball_orientation.T, np.eye(3))


def test_the_net_is_regulation(world):
    net = world.net
    lengths = net.rest_length[: net.family_counts[0]] / (1 + world.preset.net_slack)
    assert lengths.max() <= 0.12 + 1e-12  # mesh no coarser than 0.12 m
    free = ~net.pinned
    assert 0.001 <= net.masses[free].min() and net.masses[free].max() <= 0.003  # 1-3 g twine
    tied = net.rest_positions[net.pinned]
    lo, hi = tied.min(axis=0), tied.max(axis=0)
    assert lo[0] == pytest.approx(-3.66) and hi[0] == pytest.approx(3.66)
    assert hi[1] == pytest.approx(2.44)
    assert lo[2] == pytest.approx(-world.preset.net_depth)  # real depth: roof, back, sides
    # tied along posts, crossbar and rear bar, pegged on the ground
    pinned = net.rest_positions[net.pinned]
    assert (np.isclose(pinned[:, 1], NET_GROUND_TIE) | np.isclose(pinned[:, 1], 2.44)
            | (np.abs(pinned[:, 0]) > 3.65)).all()


def test_every_kind_of_outcome(world):
    cases = {
        "goal": Shot(28.0, 2.5, 1.8),
        "post": Shot(28.0, 3.72, 1.0),
        "wide": Shot(28.0, 5.0, 1.0),
        "over": Shot(28.0, 0.5, 3.2),
        "saved": Shot(25.0, 0.0, 1.3),
    }
    for kind, shot in cases.items():
        run_kick(world, shot)
        assert world.outcome.kind == kind, (kind, world.outcome)
        assert 0.2 < world.outcome.time < 1.0
    assert isinstance(world.outcome, Outcome)


def test_goal_only_when_the_whole_ball_is_over_the_line():
    prm = np.zeros(K.N_PARAMS)
    prm[K.P_RADIUS] = BALL_RADIUS
    prm[K.P_LINE_BACK] = -0.06
    prm[K.P_HALF_WIDTH] = 3.66
    prm[K.P_HEIGHT] = 2.44
    track = np.full(K.N_TRACK, -1.0)
    track[K.T_CROSSED] = 0.0
    ball = np.zeros(K.N_BALL)

    def at(z: float, x: float = 0.0, y: float = 1.0, prev: float = 0.0, t: float = 1.0):
        ball[K.B_POS:K.B_POS + 3] = (x, y, z)
        K.track_line(ball, prev, prm, t, track)

    at(0.05, prev=0.1)
    assert track[K.T_CROSSED] == 0.0
    at(-0.01, prev=0.05)
    assert track[K.T_CROSSED] == 1.0 and track[K.T_IN_MOUTH] == 1.0
    at(-0.169, prev=-0.01)  # 1 mm short of the whole ball being over the line's back edge
    assert track[K.T_GOAL_TIME] < 0
    at(-0.171, prev=-0.169, t=1.5)
    assert track[K.T_GOAL_TIME] == 1.5
    # a ball that crossed the plane outside the posts never becomes a goal
    track[:] = -1.0
    track[K.T_CROSSED] = 0.0
    at(-0.01, x=3.70, prev=0.01)
    at(-0.5, x=3.0, prev=-0.01)
    assert track[K.T_IN_MOUTH] == 0.0 and track[K.T_GOAL_TIME] < 0


def test_a_dive_the_right_way_saves_and_the_wrong_way_concedes(world):
    shot = Shot(22.0, 2.0, 1.2)
    events = run_kick(world, shot, dive="right")
    assert world.outcome.kind == "saved"
    assert world.keeper_state == "dive_right"
    assert any(e.kind == "keeper" for e in events)
    run_kick(world, shot, dive="left")
    assert world.outcome.kind == "goal"
    assert world.keeper_state == "dive_left"
    # the keeper's own velocity went into the ball: it was carried on toward +x, never in
    run_kick(world, shot, dive="right")
    assert world.ball_position[0] > shot.aim_x + 0.3
    assert not world.entered_goal


def test_a_slow_ball_into_the_keeper_is_caught_and_a_fast_one_parried(world):
    events = run_kick(world, Shot(12.0, 0.0, 1.3))
    catches = [e for e in events if e.kind == "catch"]
    assert len(catches) == 1 and catches[0].speed < world.catch_speed
    assert world.outcome == Outcome("saved", catches[0].time, "caught")
    assert world.ball_caught
    assert np.linalg.norm(world.ball_position - world.keeper_capsules[1, :3]) < 0.6
    events = run_kick(world, Shot(25.0, 0.0, 1.3))
    assert not any(e.kind == "catch" for e in events)
    assert world.outcome.detail == "parried"
    # the catch_speed hook: a keeper with "glue gloves" holds the fast one too
    world.catch_speed = 40.0
    run_kick(world, Shot(25.0, 0.0, 1.3))
    world.catch_speed = world.preset.catch_speed
    assert world.outcome.detail == "caught"


def test_the_keeper_body_is_sized_from_the_spec():
    short = MatchWorld(keeper=KeeperSpec(height=1.65, reach=0.6), net=False, flags=0)
    tall = MatchWorld(keeper=KeeperSpec(height=2.05, reach=1.0), net=False, flags=0)
    head = PART_NAMES.index("head")
    hand = PART_NAMES.index("hand_l")
    # his full height in the bare physics pose; the ready stance's clip crouches him a little
    top = lambda w: w.keeper.pose({})[head, 1] + w.keeper.pose({})[head, 6]  # noqa: E731
    assert top(short) == pytest.approx(1.65, abs=0.03)
    assert top(tall) == pytest.approx(2.05, abs=0.03)
    ready = short.keeper_capsules[head, 1] + short.keeper_capsules[head, 6]
    assert top(short) - 0.06 < ready < top(short) - 0.01
    fingertip = lambda w: w.keeper_capsules[hand, 6] + np.linalg.norm(  # noqa: E731
        w.keeper_capsules[hand, :3] - w.keeper_capsules[PART_NAMES.index("arm_l"), :3])
    assert fingertip(short) == pytest.approx(0.6) and fingertip(tall) == pytest.approx(1.0)
    tall.keeper_scale = 1.5  # the "giant keeper" hook
    tall.step()
    assert top(tall) == pytest.approx(1.5 * 2.05, abs=0.05)


def test_keeper_moves_along_the_line_and_dives_once():
    world = MatchWorld(keeper=KeeperSpec(speed=4.0), net=False, flags=0)
    world.keeper_move(1.0)
    for _ in range(30):
        world.step()
    assert world.keeper.x == pytest.approx(4.0 * 0.5)
    assert world.keeper_state == "step_right"
    world.keeper_speed_factor = 0.5
    world.keeper_move(-1.0)
    for _ in range(30):
        world.step()
    assert world.keeper.x == pytest.approx(2.0 - 1.0)
    assert world.keeper_dive("up") is True
    assert world.keeper_dive("left") is False  # at most once per kick
    with pytest.raises(ValueError, match="keeper dive"):
        world.keeper_dive("sideways")


def test_a_spin_shot_curls_the_right_way_by_the_right_amount():
    world = MatchWorld(net=False, flags=0, goalkeeper=False)

    def crossing(spin):
        world.reset()
        world.kick(Shot(30.0, 0.0, 1.5, spin=spin))
        while world.crossing is None:
            world.step()
        return world.crossing

    straight = crossing((0.0, 0.0, 0.0))
    assert straight[0] == pytest.approx(0.0, abs=1e-9)
    assert straight[1] == pytest.approx(1.5, abs=0.01)  # the aim solver hits the aim
    left = crossing((0.0, 60.0, 0.0))
    right = crossing((0.0, -60.0, 0.0))
    # closed form for constant lift: x = rho A C_L d^2 / (4 m), C_L = r w / v
    expected = AIR_DENSITY * BALL_AREA * (BALL_RADIUS * 60.0 / 30.0) * 11.0**2 / (4 * BALL_MASS)
    assert left[0] < 0 < right[0]  # +y spin curls toward -x
    assert -left[0] == pytest.approx(expected, rel=0.1)
    assert left[0] == pytest.approx(-right[0], rel=1e-9)
    half = crossing((0.0, 30.0, 0.0))
    assert half[0] == pytest.approx(left[0] / 2, rel=0.02)


def test_wind_and_slow_motion_hooks_move_the_ball():
    world = MatchWorld(net=False, flags=0, goalkeeper=False)
    world.kick(Shot(25.0, 0.0, 1.5))
    for _ in range(10):
        world.step()
    calm = world.ball_position
    world.reset()
    world.set_wind((10.0, 0.0, 0.0))
    world.kick(Shot(25.0, 0.0, 1.5))
    for _ in range(10):
        world.step()
    # drift ~ (k/m) |v| w t^2 / 2 with k = rho Cd A / 2: about 5 cm in 1/6 s at 25 m/s
    drift = 0.5 * AIR_DENSITY * 0.25 * BALL_AREA / BALL_MASS * 25.0 * 10.0 * (10 / 60) ** 2 / 2
    assert world.ball_position[0] - calm[0] == pytest.approx(drift, rel=0.15)
    world.reset()
    world.set_wind((0.0, 0.0, 0.0))
    world.ball_time_scale = 0.5
    world.kick(Shot(25.0, 0.0, 1.5))
    for _ in range(20):
        world.step()
    # half speed, twice the frames: the same point (to the first-order error of the finer dt)
    assert world.ball_position == pytest.approx(calm, abs=0.003)
    assert world.ball_velocity[2] < -20.0  # it is the clock that slowed, not the ball


def state_hash(world: MatchWorld) -> str:
    h = hashlib.sha256()
    for arr in [world.ball_position, world.ball_velocity, world.keeper_capsules,
                *[c.positions for c in world.cloths], *[c.velocities for c in world.cloths]]:
        h.update(np.ascontiguousarray(arr).tobytes())
    return h.hexdigest()


DETERMINISM_SCRIPT = """
from game.physics import MatchWorld, Shot
from tests.physics.test_world import kick_for_determinism, state_hash
w = MatchWorld(flags=2, wind=(3.0, 0.0, 1.0), seed=7)
kick_for_determinism(w)
print(state_hash(w))
"""


def kick_for_determinism(world: MatchWorld) -> None:
    world.set_wind((3.0, 0.0, 1.0), gust=0.4)
    world.kick(Shot(38.0, -2.9, 2.0, spin=(0.0, 20.0, 5.0)))
    world.keeper_dive("left")
    for _ in range(90):
        world.step()


@pytest.mark.slow
def test_the_same_kick_is_bit_identical_in_two_worlds_and_two_processes():
    a = MatchWorld(flags=2, wind=(3.0, 0.0, 1.0), seed=7)
    b = MatchWorld(flags=2, wind=(3.0, 0.0, 1.0), seed=7)
    kick_for_determinism(a)
    kick_for_determinism(b)
    assert state_hash(a) == state_hash(b)
    a.reset()
    kick_for_determinism(a)  # and again after a reset
    assert state_hash(a) == state_hash(b)
    out = subprocess.run([sys.executable, "-c", DETERMINISM_SCRIPT], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout.split()[-1]
    assert out == state_hash(b)
    # a different kick really gives a different state (the hash is not blind)
    a.reset()
    a.kick(Shot(38.0, -2.9, 2.01))
    for _ in range(90):
        a.step()
    assert state_hash(a) != state_hash(b)


def test_steps_are_counted_per_component():
    world = MatchWorld(flags=1)
    world.step()
    world.kick(Shot(20.0, 0.0, 1.0))
    world.step()
    steps = world.component_steps
    assert set(steps) == {"net", "flag_left", "keeper", "ball"}
    assert steps["keeper"] == 2
    assert steps["net"] == world.net.substeps >= 2 * world.preset.substeps
    assert steps["ball"] == world.last_substeps  # the ball only counts once kicked


@pytest.mark.parametrize("field,value", [("height", 2.5), ("reach", 0.2), ("speed", 0.0),
                                         ("dive", 12.0), ("reaction", -1.0)])
def test_keeper_numbers_out_of_range_name_the_field(field, value):
    with pytest.raises(ValueError, match=f"KeeperSpec.{field}"):
        KeeperSpec(**{field: value})


def test_bad_inputs_are_refused_clearly_and_the_world_goes_on():
    world = MatchWorld(net=False, flags=0)
    with pytest.raises(ValueError, match="shot speed"):
        world.kick(Shot(-3.0, 0.0, 1.0))
    with pytest.raises(ValueError, match="finite"):
        world.kick(Shot(20.0, float("nan"), 1.0))
    with pytest.raises(ValueError, match="wind"):
        world.set_wind((1.0, float("inf"), 0.0))
    world.keeper_move(float("nan"))  # a broken input device: the keeper just stands
    world.step()
    assert world.keeper_state == "stand"
    world.kick(Shot(20.0, 1.0, 1.0))  # the refused kicks left no trace
    world.step()
    assert world.ball_position[2] < 11.0
    with pytest.raises(RuntimeError, match="already kicked"):
        world.kick(Shot(20.0, 1.0, 1.0))
