"""The cases that break cloth and ball simulators (../shared/PHYSICS.md), each with numbers."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from game.physics import FRAME_DT, MatchWorld, Shot, get_preset
from game.physics import kernels as K
from game.physics.cloth import ClothMaterial, grid_cloth
from game.physics.constants import BALL_RADIUS, POST_RADIUS
from game.physics.goal import goal_frame
from game.sim.__main__ import went_through_net


@pytest.fixture(scope="module")
def world() -> MatchWorld:
    """One world for the module (reset per test): building the net once keeps tests fast."""
    return MatchWorld(flags=0, goalkeeper=False)


def play(world: MatchWorld, shot: Shot, seconds: float = 2.0) -> dict:
    """Kick and run; return what the checks need, watching every frame."""
    world.reset()
    world.kick(shot)
    return watch(world, seconds)


def watch(world: MatchWorld, seconds: float) -> dict:
    escaped = False
    substeps = []
    deepest = np.inf
    for _ in range(int(round(seconds / FRAME_DT))):
        world.step()
        escaped = escaped or went_through_net(world)
        substeps.append(world.last_substeps)
        deepest = min(deepest, float(world.ball_position[2]))
    return {"escaped": escaped, "substeps": substeps, "deepest": deepest}


@pytest.mark.parametrize("aim", [(3.3, 2.2), (0.0, 1.2), (-3.4, 0.3)],
                         ids=["top corner", "middle of the back net", "bottom corner"])
def test_a_45_ms_shot_stays_in_the_net(world, aim):
    run = play(world, Shot(45.0, *aim))
    assert world.outcome.kind == "goal"
    assert not run["escaped"]
    assert world.nonfinite_frames == 0
    # near the goal (drag has taken ~10% of the speed) the ball moves <= r/2 per substep
    assert max(run["substeps"]) >= math.ceil(0.85 * 45.0 * FRAME_DT / (0.5 * BALL_RADIUS))
    assert world.max_strain_structural < 1.16  # the constraint held (2 rounds: a few % over)
    assert world.max_strain_shear < 1.16
    assert world.max_penetration < 0.02  # no net mass left deep inside the ball
    # the net gave (bulged) but stopped it well short of a metre behind its back wall
    assert -get_preset().net_depth - 0.8 < run["deepest"] < -0.5


@pytest.mark.parametrize("speed", [5.0, 15.0, 25.0, 35.0, 45.0])
@pytest.mark.parametrize("target", [(1.5, 1.0), (-3.3, 2.1)], ids=["back net", "corner"])
def test_no_tunnelling_through_the_net_at_any_shot_speed(world, speed, target):
    """Straight at the net from 1.5 m out, so that even 5 m/s arrives at full speed."""
    world.reset()
    x, y = target
    world.place_ball((x, y, 1.5), (0.0, 0.0, -speed))
    run = watch(world, 2.0)
    assert world.entered_goal
    assert not run["escaped"]
    assert run["deepest"] > -get_preset().net_depth - 0.8
    assert world.nonfinite_frames == 0


def test_a_low_curling_shot_cannot_slip_under_the_pegged_side_net():
    """Found by a random sweep of shots: with the pegs at exactly y = 0 a low ball touched them
    only at its lowest point, slid over them lifting the row above, and left through the side.
    """
    world = MatchWorld(flags=0)
    world.set_wind((2.9, 0.0, 2.7), gust=0.3)
    world.kick(Shot(22.62, 3.466, 0.412, spin=(-36.25, 19.9, -14.75)))
    world.keeper_dive("left")
    run = watch(world, 3.0)
    assert world.outcome.kind == "goal"
    assert not run["escaped"]
    assert abs(world.ball_position[0]) < 3.66 + 0.6


@pytest.mark.parametrize("preset", ["low", "medium"])
def test_a_shot_into_the_rear_corner_stanchion_is_stopped_by_it(preset):
    """Also from the sweep: a ball meeting only tied masses (the rear corner stanchion) pushed
    no free mass, so the reaction never ran and the ball left through the corner."""
    world = MatchWorld(preset, flags=0)
    world.set_wind((4.46, 0.0, 1.57), gust=0.3)
    world.kick(Shot(42.31, 3.124, 0.356, spin=(4.6, 0.28, 4.75)))
    world.keeper_dive("up")
    run = watch(world, 3.0)
    assert world.outcome.kind == "goal"
    assert not run["escaped"]
    assert run["deepest"] > -get_preset().net_depth - 0.3


@pytest.mark.parametrize("height", [0.3, 1.0, 1.9])
def test_straight_at_a_corner_stanchion_the_tied_masses_stop_the_ball(world, height):
    world.reset()
    corner = np.array([3.66, height, -get_preset().net_depth])
    start = corner + np.array([-0.6, 0.0, 1.2])
    velocity = 35.0 * (corner - start) / np.linalg.norm(corner - start)
    world.place_ball(tuple(start), tuple(velocity))
    run = watch(world, 1.0)
    assert not run["escaped"]
    assert run["deepest"] > corner[2] - 0.3


def test_a_shot_onto_the_post_crossbar_junction_bounces_off_it(world):
    junction = goal_frame()[2, :3]  # the corner where the left post meets the crossbar
    world.reset()
    world.kick(Shot(35.0, float(junction[0]), float(junction[1])))
    closest = np.inf
    for _ in range(90):
        world.step()
        p = world.ball_position
        for seg in goal_frame():
            a, b = seg[:3], seg[3:6]
            t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0, 1)
            closest = min(closest, float(np.linalg.norm(p - (a + t * (b - a)))))
    assert world.outcome.kind == "post"
    assert world.nonfinite_frames == 0
    assert closest >= BALL_RADIUS + POST_RADIUS - 1e-9  # never inside the frame
    assert world.ball_velocity[2] > 0 or world.ball_position[2] > 0  # it came back out


def test_a_net_mass_exactly_at_the_ball_centre_is_pushed_out_finitely(world):
    world.reset()
    net = world.net
    k = int(np.argmin(np.linalg.norm(net.positions - [0.0, 1.2, -1.5], axis=1)))
    world.place_ball(tuple(net.positions[k]))  # distance exactly zero
    world.step()
    assert world.finite
    d = np.linalg.norm(net.positions - world.ball_position, axis=1)
    assert d.min() >= BALL_RADIUS - 0.01  # out of the ball (within the reported residual)
    assert np.isfinite(world.ball_velocity).all()
    assert np.linalg.norm(world.ball_velocity) < 2.0  # no blow-up from a 1/0 force


@pytest.mark.parametrize("inv_dt, skin", [
    (60.0, 0.004),  # a long step: the seed's delta
    (1000.0, 16.0 * 9.81 / 1000.0 ** 2),  # a short one: the skin 16 g dt^2 (0.16 mm)
])
def test_the_kernels_fallback_direction_for_a_mass_at_the_centre(inv_dt, skin):
    pos = np.array([[0.0, 1.0, 0.0]])
    vel = np.zeros((1, 3))
    ball = np.zeros(K.N_BALL)
    ball[K.B_POS:K.B_POS + 3] = (0.0, 1.0, 0.0)
    ball[K.B_VEL:K.B_VEL + 3] = (0.0, 0.0, -5.0)
    prm = np.zeros(K.N_PARAMS)
    prm[K.P_RADIUS] = BALL_RADIUS
    prm[K.P_DELTA] = 0.004
    prm[K.P_MASS] = 0.43
    prm[K.P_GRAVITY] = 9.81
    pushed = K.net_ball_collide(pos, vel, np.full(1, 500.0), np.full(1, 0.002), ball, prm, 0, 1,
                                inv_dt, np.zeros(K.N_STATS))
    assert pushed == 1
    share = 500.0 / (500.0 + 1.0 / 0.43)  # the mass's share of the overlap, by inverse mass
    # along the motion, to r + the skin: min(delta, CONTACT_SKIN g dt^2)
    assert pos[0] == pytest.approx([0.0, 1.0, -share * (BALL_RADIUS + skin)], rel=1e-12)
    # the inelastic impulse: both end at the common speed, momentum kept
    common = 0.43 * -5.0 / (0.43 + 0.002)
    assert vel[0, 2] == pytest.approx(common)
    assert ball[K.B_VEL + 2] == pytest.approx(common)


def test_a_collapsed_cell_gets_no_wind_force_and_stays_finite():
    material = ClothMaterial(ea=(0.5, 0.15, 0.05), tau=(0.1, 0.1, None), damping=0.3, wind=3.0)
    flag = grid_cloth("flag", (0.0, 2.0, 0.0), (0.6, 0.0, 0.0), (0.0, -0.4, 0.0), (6, 4), 0.13,
                      material)
    corner = [0, 1, 5, 6]  # masses of the first cell of the first two columns collapse together
    flag.positions[corner] = flag.positions[6]
    K.vertex_normals(flag.positions, flag.triangles, flag.triangle_runs, flag.normals, flag.force)
    lengths = np.linalg.norm(flag.normals, axis=1)
    assert np.isfinite(flag.normals).all()
    assert np.all((np.abs(lengths - 1) < 1e-12) | (lengths == 0))
    from tests.physics.helpers import advance, cloth_params

    stats = advance(flag, cloth_params(wind=(8.0, 0.0, 3.0), iterations=2), 600,
                    0.5 * flag.stable_dt())
    assert stats[K.S_FINITE] == 1.0
    assert np.isfinite(flag.positions).all()


def test_springs_100x_stiffer_take_more_substeps_and_stay_finite():
    base = get_preset("medium")
    stiff = base.with_changes(net_ea_structural=base.net_ea_structural * 100,
                              net_ea_shear=base.net_ea_shear * 100,
                              net_ea_flexion=base.net_ea_flexion * 100)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no warning needed: the substeps suffice
        world = MatchWorld(stiff, flags=0, goalkeeper=False)
        world.kick(Shot(30.0, 1.0, 1.0))
        for _ in range(60):
            world.step()
    bound = world.net.stable_dt()
    assert world.last_substeps >= FRAME_DT / bound  # inside the stability bound
    assert world.last_substeps >= 8 * base.substeps
    assert world.nonfinite_frames == 0
    assert world.outcome.kind == "goal"


def test_a_stiffness_beyond_the_substep_cap_warns_clearly():
    base = get_preset("medium")
    stiff = base.with_changes(net_ea_structural=base.net_ea_structural * 100, max_substeps=20)
    world = MatchWorld(stiff, flags=0, goalkeeper=False)
    with pytest.warns(RuntimeWarning, match="capped at 20"):
        world.step()
    assert world.last_substeps == 20


def test_wind_at_40_ms_with_gusts_keeps_the_flags_finite_and_bounded():
    world = MatchWorld(net=False, flags=2, goalkeeper=False)
    world.set_wind((40.0, 0.0, 10.0), gust=0.5)
    for _ in range(180):
        world.step()
    assert world.nonfinite_frames == 0
    for flag in world.flags:
        assert np.isfinite(flag.positions).all()
        # the bound holds in a gale (issue 15: tethers and rounds to a residual); before, the
        # flag stretched to 1.7 here, and that stretch was most of what "blown 0.4-0.5 m
        # downwind" measured, so that check went (tests/physics/test_strain_bound.py)
        assert flag.strains("structural").max() <= 1.105
        # still a flag hanging off its pole: no mass farther from the pole than the flag is long
        pole = flag.rest_positions[flag.pinned]
        reach = np.linalg.norm(flag.positions[:, None, :2] - pole[None, :, :2], axis=2).min(1)
        assert reach.max() <= 0.9 * 1.105
    loose = MatchWorld(get_preset("medium", tau_structural=None, tau_shear=None), net=False,
                       flags=1, goalkeeper=False)
    loose.set_wind((40.0, 0.0, 10.0), gust=0.5)
    for _ in range(180):
        loose.step()
    assert loose.flags[0].strains("structural").max() > 1.3  # 1.54 (x4 flag material)


def test_a_50_ms_frame_hiccup_takes_more_substeps_and_loses_nothing(world):
    world.reset()
    world.kick(Shot(35.0, 1.0, 1.5))
    while world.ball_position[2] > 4.0:
        world.step()
    world.step(0.05)  # three frames in one, right as the ball reaches the goal
    assert world.last_substeps >= math.ceil(0.85 * 35.0 * 0.05 / (0.5 * BALL_RADIUS))
    escaped = False
    for _ in range(90):
        world.step()
        escaped = escaped or went_through_net(world)
    assert world.outcome.kind == "goal"
    assert not escaped
    assert world.nonfinite_frames == 0


@pytest.mark.parametrize(("rounds", "top_speed", "top_range"), [(4, 0.2, 0.005),
                                                               (8, 0.2, 0.005),
                                                               (2, 0.2, 0.005)],
                         ids=["4 rounds (medium)", "8 rounds", "2 rounds"])
def test_a_ball_dropped_on_the_roof_comes_to_rest_on_it(world, rounds, top_speed, top_range):
    """Measured over the last second when issue 15's momentum-exchanging contact came (with
    the seed's fixed 4 mm gap): 8 rounds 0.131 m/s, 2 rounds 0.120 m/s top speed (the seed's
    reaction, which took all of the ball's normal speed into the net, had 0.027 and 0.002
    m/s): the roof gives and rocks the ball gently instead of holding it dead; it still holds
    it (height, range, no creeping)."""
    if rounds != world.preset.iterations:
        world = MatchWorld(get_preset(world.preset, iterations=rounds), flags=0,
                           goalkeeper=False)
    world.reset()
    world.place_ball((0.0, 2.9, -0.8))
    speeds, heights, places = [], [], []
    for _ in range(300):
        world.step()
        speeds.append(float(np.linalg.norm(world.ball_velocity)))
        heights.append(float(world.ball_position[1]))
        places.append(world.ball_position.copy())
    assert min(heights) > 2.0  # held by the roof, not fallen through it
    assert max(speeds[-60:]) < top_speed  # and at rest, not hopping about
    assert max(heights[-60:]) - min(heights[-60:]) < top_range
    assert np.linalg.norm(places[-1] - places[-60]) < 0.01  # not creeping along the roof
    assert world.max_penetration < 0.01


def test_a_nan_in_one_mass_resets_that_cloth_and_play_goes_on():
    world = MatchWorld(flags=2)
    world.kick(Shot(30.0, 1.0, 1.0))
    for _ in range(5):
        world.step()
    flag_before = world.flags[0].positions.copy()
    world.net.positions[100, 1] = np.nan
    with pytest.warns(RuntimeWarning, match="net went non-finite"):
        world.step()
    assert world.net.resets == 1
    assert np.isfinite(world.net.positions).all()  # reset, not spread
    assert world.flags[0].resets == 0
    assert not np.array_equal(world.flags[0].positions, flag_before)  # flags kept moving
    assert world.nonfinite_frames == 1
    while not world.settled:
        world.step()
    assert world.outcome.kind == "goal"  # the kick still finished
    assert world.nonfinite_frames == 1


@pytest.mark.slow
def test_a_sweep_of_random_shots_never_leaves_through_the_net():
    """12 seeded random kicks (speed, aim in and around the goal, spin, wind, dive); the
    sweep that found the pegged-rope bug ran 250 of these, here a quick sample stays."""
    from game.sim.__main__ import run_shot

    rng = np.random.default_rng(2026)
    outcomes = set()
    for _ in range(12):
        shot = Shot(float(rng.uniform(12, 45)), float(rng.uniform(-4.0, 4.0)),
                    float(rng.uniform(0.1, 2.6)), spin=tuple(rng.normal(0.0, 25.0, 3)))
        result = run_shot(shot, dive=str(rng.choice(["none", "left", "right", "up"])),
                          wind=(float(rng.normal(0, 5)), 0.0, float(rng.normal(0, 5))),
                          gust=0.3, seconds=2.0)
        assert result["finite"] and not result["ball_escaped"] and result["cloth_resets"] == 0
        assert result["max_strain_structural"] < 1.25
        outcomes.add(result["outcome"])
    assert "goal" in outcomes and len(outcomes) >= 2  # the sample is not all one kind
