"""Issue 15 part 1: the ball and the net exchange momentum (kernels.net_ball_collide).

One contact pass (net_ball_collide) keeps the total momentum of ball and masses to rounding and
books exactly the energy it takes; an isolated contact (no gravity, no pins, no air, no
damping) never gains energy and keeps the total momentum to 1e-9 over whole frames (the
taut-net reaction hands what it takes to the free net as a whole); a 30 m/s shot into the
middle of the back net is taken by the net: it bulges and the ball stays in the goal.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from game.bench import play_checks
from game.physics import FRAME_DT, MatchWorld, Shot, driver, get_preset, xpbd
from game.physics import kernels as K
from game.physics.cloth import grid_cloth
from game.physics.constants import BALL_RADIUS, GOAL_HALF_WIDTH
from game.physics.goal import net_material
from game.physics.presets import DEFAULT_PRESET
from game.physics.world import energy_report

BALL_MASS = 0.43


def momentum(ball: np.ndarray, mass: np.ndarray, vel: np.ndarray) -> np.ndarray:
    return BALL_MASS * ball[K.B_VEL:K.B_VEL + 3] + (mass[:, None] * vel).sum(axis=0)


def kinetic(ball: np.ndarray, mass: np.ndarray, vel: np.ndarray) -> float:
    v = ball[K.B_VEL:K.B_VEL + 3]
    return 0.5 * BALL_MASS * float(v @ v) + 0.5 * float((mass * (vel * vel).sum(axis=1)).sum())


def contact_params() -> np.ndarray:
    prm = np.zeros(K.N_PARAMS)
    prm[K.P_RADIUS] = BALL_RADIUS
    prm[K.P_DELTA] = 0.004
    prm[K.P_MASS] = BALL_MASS
    prm[K.P_NET_MU] = 0.5
    prm[K.P_GRAVITY] = 9.81  # the contact's skin: min(delta, 16 g dt^2), 2.7 mm at dt 1/240 s
    return prm


def test_one_contact_pass_keeps_momentum_and_books_the_energy_it_takes():
    """Masses inside the ball with velocities of their own, some sliding: the impulses keep
    the momentum to rounding, and the kinetic energy drops by exactly what stats books."""
    rng = np.random.default_rng(3)
    n = 12
    ball = np.zeros(K.N_BALL)
    ball[K.B_VEL:K.B_VEL + 3] = (1.5, -2.0, -28.0)
    directions = rng.normal(size=(n, 3))
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    pos = directions * rng.uniform(0.2, 0.95, size=(n, 1)) * BALL_RADIUS
    vel = rng.normal(scale=3.0, size=(n, 3))
    mass = rng.uniform(0.001, 0.004, size=n)
    inv_mass = 1.0 / mass
    stats = np.zeros(K.N_STATS)
    p0 = momentum(ball, mass, vel)
    e0 = kinetic(ball, mass, vel)
    pushed = K.net_ball_collide(pos, vel, inv_mass, mass, ball, contact_params(), 0, n, 240.0,
                                stats)
    assert pushed == n
    p1 = momentum(ball, mass, vel)
    e1 = kinetic(ball, mass, vel)
    assert np.linalg.norm(p1 - p0) <= 1e-12 * np.linalg.norm(p0)
    assert stats[K.S_E_CONTACT] > 0.0
    assert e0 - e1 == pytest.approx(stats[K.S_E_CONTACT], rel=1e-9)
    # the ball gave momentum to the masses it hit: it slowed, they sped up along its way
    assert ball[K.B_VEL + 2] > -28.0
    # every mass left the ball (most of each overlap goes to the light mass)
    centre = ball[K.B_POS:K.B_POS + 3]
    assert (np.linalg.norm(pos - centre, axis=1) > BALL_RADIUS).all()


def free_patch_world(speed: float):
    """A free 1 m x 1 m patch of net in mid-air far from the goal and a ball flying at its
    middle, with gravity, air, drag and damping all off: nothing outside the two."""
    world = MatchWorld(flags=0, goalkeeper=False)
    world.place_ball((0.0, 5.0, 5.6))  # sets the ball's parameters (mass, radius...)
    prm = world._prm.copy()
    prm[K.P_GRAVITY] = 0.0
    prm[K.P_DRAG_K] = 0.0
    prm[K.P_LIFT_K] = 0.0
    prm[K.P_WIND:K.P_WIND + 3] = 0.0
    prm[K.P_BALL_ACTIVE] = 1.0
    prm[K.P_BALL_TIME] = 1.0
    patch = grid_cloth("patch", (-0.5, 5.5, 5.0), (1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (8, 8),
                       0.2, replace(net_material(get_preset()), slack=0.0), pinned_columns=())
    patch.damping[:] = 0.0
    patch.wind_coefficient[:] = 0.0
    patch.skin_coefficient[:] = 0.0
    ball = np.zeros(K.N_BALL)
    ball[K.B_POS:K.B_POS + 3] = (0.03, 5.02, 5.6)
    ball[K.B_VEL:K.B_VEL + 3] = (0.0, 0.0, -speed)
    ball[K.B_CAUGHT] = -1.0
    ball[K.B_IN_NET] = -1e9
    return world, prm, patch, ball


def run_patch(world, prm, patch, ball, frames: int, n_sub: int, solver: str = "springs"):
    xp = solver == "xpbd"
    net = driver.net_arrays(patch, xpbd.prepare(patch) if xp else None)
    track = np.full(K.N_TRACK, -1.0)
    caps = world.keeper_capsules
    stats = np.zeros(K.N_STATS)
    events = K.empty_events()
    p0 = momentum(ball, patch.masses, patch.velocities)
    energies = []
    booked = 0.0
    for f in range(frames):
        stats[K.S_EVENTS] = 0.0
        driver.match_frame(driver.XPBD if xp else driver.SPRINGS, driver.LEDGER, n_sub,
                           FRAME_DT / n_sub, f * FRAME_DT, prm, net, ball, track, world._segs,
                           caps, caps, world._catchable, events, stats)
        booked += stats[K.S_E_CONTACT]
        v = ball[K.B_VEL:K.B_VEL + 3]
        energies.append(0.5 * BALL_MASS * float(v @ v) + patch.energy(gravity=0.0))
    drift = np.linalg.norm(momentum(ball, patch.masses, patch.velocities) - p0)
    return drift / np.linalg.norm(p0), energies, booked


SOLVERS = ("springs", "xpbd")


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("speed", [8.0, 30.0])
def test_an_isolated_contact_never_gains_energy(speed, solver):
    world, prm, patch, ball = free_patch_world(speed)
    e0 = 0.5 * BALL_MASS * speed**2 + patch.energy(gravity=0.0)
    _, energies, booked = run_patch(world, prm, patch, ball, 40, 16, solver)
    assert max(energies) <= e0 * (1.0 + 1e-12)
    assert booked > 0.0  # the ball did hit the patch (the impulses booked their loss)


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("speed", [8.0, 30.0])
def test_an_isolated_contact_keeps_momentum_to_1e_9(speed, solver):
    world, prm, patch, ball = free_patch_world(speed)
    drift, _, _ = run_patch(world, prm, patch, ball, 40, 16, solver)
    assert drift < 1e-9
    # and the momentum did change hands: the patch carries a good share of it away
    carried = (patch.masses[:, None] * patch.velocities).sum(axis=0)[2]
    assert carried < -0.2 * BALL_MASS * speed


def match_world(solver: str):
    """The world a match plays at the default preset (the match scene, its cloths relaxed as
    game.match.session.make_world builds them), without the keeper, whom a shot at the middle
    would hit: a net only hung still creeps, and that creep would count as bulge."""
    return play_checks.match_world(get_preset(DEFAULT_PRESET, solver=solver))


@pytest.fixture(scope="module", params=SOLVERS)
def shot_30(request):
    world = match_world(request.param)
    world.kick(Shot(30.0, 0.0, 1.2))
    bulge = 0.0
    ledgers = []
    for _ in range(int(round(2.5 / FRAME_DT))):
        world.step()
        ledgers.append(world.last_ledger)
        moved = world.net.positions - world.net.rest_positions
        bulge = max(bulge, float(np.sqrt((moved * moved).sum(axis=1)).max()))
    return world, bulge, energy_report(ledgers)


def test_a_30_mps_shot_into_the_back_net_bulges_it_half_a_metre(shot_30):
    """Both solvers, the taut rule in both (XPBD bulged the relaxed net 0.467 m while it kept
    the wall reaction: docs/PHYSICS.md, "XPBD and the taut rule")."""
    world, bulge, _ = shot_30
    assert world.outcome.kind == "goal"
    assert bulge >= 0.5


def test_a_30_mps_shot_into_the_back_net_holds_the_strain_bound(shot_30):
    world, _, _ = shot_30
    assert 1.05 < max(world.max_strain_structural, world.max_strain_shear) <= 1.105


def test_a_30_mps_shot_into_the_back_net_stays_in_the_goal(shot_30):
    world, _, _ = shot_30
    x, _, z = world.ball_position
    assert z <= -0.5  # at least half a metre behind the line after 2.5 s
    assert abs(x) < GOAL_HALF_WIDTH
    assert world.max_penetration < 0.02


def test_the_energy_ledger_of_the_30_mps_shot_adds_up_to_the_balls_loss(shot_30):
    """Every stage of the frame books what it removed; the parts add up to the ball's kinetic
    loss from its first touch to the net's energy peak (within 2%), and each is what it says:
    the contact took energy, the net gained some, the constraint took some."""
    _, _, energy = shot_30
    lost = energy["ball_kinetic_lost"]
    assert lost > 50.0  # the ball arrives at about 25 m/s (134 J) and is stopped
    parts = (energy["net_kinetic_elastic_peak"] + energy["gravitational_gained"]
             + energy["dissipated_damping"] + energy["dissipated_constraint"]
             + energy["dissipated_contact"] + energy["other"])
    assert abs(lost - parts) <= 0.02 * lost
    assert energy["dissipated_contact"] > 0.0
    assert energy["dissipated_constraint"] > 0.0
    assert energy["net_kinetic_elastic_peak"] > 0.0
    assert energy["from_time"] < energy["peak_time"]


@pytest.mark.parametrize("speed", [35.0, 45.0])
@pytest.mark.parametrize("aim", [(0.0, 1.2), (2.5, 1.0), (3.2, 2.1), (-3.2, 0.3)],
                         ids=["middle", "right", "top corner", "low corner"])
def test_a_hard_shot_stays_in_the_xpbd_net(speed, aim):
    """XPBD under the taut rule: the net takes the ball and does not throw it back out. With
    the springs' positions-only overlap its passes pushed a 35 m/s ball back over the line
    (z +0.41 m after 2.5 s in the middle, +0.49 m at 45 m/s to the right: docs/PHYSICS.md,
    "XPBD and the taut rule")."""
    world = match_world("xpbd")
    world.kick(Shot(speed, *aim))
    for _ in range(int(round(2.5 / FRAME_DT))):
        world.step()
    x, _, z = world.ball_position
    assert world.outcome.kind == "goal"
    assert z < -BALL_RADIUS and abs(x) < GOAL_HALF_WIDTH  # the whole ball in the goal at 2.5 s
    assert world.max_penetration < 0.02
    # the strain bound (issue 15 part 2) after XPBD's passes too (1.14-1.17 without them)
    assert max(world.max_strain_structural, world.max_strain_shear) <= 1.105
