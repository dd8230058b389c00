"""The integrator and the cloth model against answers known in closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

from game.physics import MatchWorld, get_preset
from game.physics.cloth import ClothMaterial, grid_cloth, springs_cloth
from game.physics.constants import GRAVITY
from tests.physics.helpers import advance, cloth_params


def one_spring(k: float, m: float, rest: float, stretch: float):
    """A mass on a spring whose other end is fixed, pulled out by `stretch`."""
    return springs_cloth("spring", np.array([[0.0, 0, 0], [rest + stretch, 0, 0]]),
                         np.array([1.0, m]), np.array([True, False]), np.array([[0, 1]]),
                         np.array([k]), np.array([rest]))


def test_a_ball_without_drag_flies_the_parabola_of_symplectic_euler():
    """Drag off, no spin: x moves at constant speed and y = y0 + v t - g t^2/2 - g t dt/2."""
    world = MatchWorld(get_preset("medium", drag_coefficient=0.0), net=False, flags=0)
    v0 = np.array([3.0, 4.0, -10.0])
    world.place_ball((0.0, 5.0, 11.0), tuple(v0))
    frames = 30
    for _ in range(frames):
        world.step()
    t = frames / 60.0
    dt = (1 / 60.0) / world.last_substeps
    expected = np.array([0.0, 5.0, 11.0]) + v0 * t
    expected[1] -= 0.5 * GRAVITY * t * t + 0.5 * GRAVITY * t * dt
    assert np.allclose(world.ball_position, expected, atol=1e-9)
    # the first-order term g t dt / 2 is really there (1 cm at 4 substeps), so the 1e-9 match
    # above tells symplectic Euler apart from the exact parabola
    assert world.last_substeps == world.preset.substeps
    assert 0.5 * GRAVITY * t * dt > 1e-3


def test_a_mass_on_a_spring_keeps_the_period_of_symplectic_euler():
    """Period 2 pi sqrt(m/k), with the integrator's frequency running high by (w dt)^2 / 24."""
    k, m, dt = 50.0, 0.2, 1e-3
    cloth = one_spring(k, m, 1.0, 0.1)
    prm = cloth_params(gravity=0.0)
    xs = []
    for _ in range(20000):
        advance(cloth, prm, 1, dt)
        xs.append(cloth.positions[1, 0] - 1.0)
    xs = np.array(xs)
    t = np.arange(1, len(xs) + 1) * dt
    up = np.flatnonzero((xs[:-1] < 0) & (xs[1:] >= 0))
    crossings = t[up] + dt * (-xs[up]) / (xs[up + 1] - xs[up])
    period = float(np.diff(crossings).mean())
    omega = math.sqrt(k / m)
    exact = 2 * math.pi / omega
    assert period == pytest.approx(exact, rel=1e-4)
    shortening = (exact - period) / exact
    assert shortening == pytest.approx((omega * dt) ** 2 / 24, rel=0.02)
    # amplitude neither grows nor decays (no damping, symplectic)
    assert np.abs(xs[-2000:]).max() == pytest.approx(0.1, rel=0.01)


def test_symplectic_euler_converges_at_first_order():
    """Error of the spring's position at t = 1 s against A cos(w t), for dt halving 4 times."""
    k, m, amp = 50.0, 0.2, 0.1
    omega = math.sqrt(k / m)
    dts = [4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4]
    errors = []
    for dt in dts:
        cloth = one_spring(k, m, 1.0, amp)
        advance(cloth, cloth_params(gravity=0.0), int(round(1.0 / dt)), dt)
        errors.append(abs(cloth.positions[1, 0] - 1.0 - amp * math.cos(omega)))
    slope = np.polyfit(np.log(dts), np.log(errors), 1)[0]
    assert slope == pytest.approx(1.0, abs=0.05)


def catenary_sag(span: float, length: float) -> float:
    """Sag of a chain of `length` hung between two points `span` apart at the same height."""
    lo, hi = 1e-3, 1e3  # solve length = 2 a sinh(span / 2a) for a by bisection
    for _ in range(200):
        a = math.sqrt(lo * hi)
        if 2 * a * math.sinh(span / (2 * a)) > length:
            lo = a
        else:
            hi = a
    return a * (math.cosh(span / (2 * a)) - 1)


def test_a_hanging_chain_sags_like_a_catenary():
    links, span, length = 40, 2.0, 2.4
    n = links + 1
    x = np.linspace(-span / 2, span / 2, n)
    pos = np.stack([x, np.full(n, 5.0), np.zeros(n)], axis=1)
    pinned = np.zeros(n, dtype=bool)
    pinned[[0, -1]] = True
    rest = length / links
    ea = 4000.0  # stiff: the chain stretches ~0.1% under its own weight
    chain = springs_cloth("chain", pos, np.full(n, 0.01), pinned,
                          np.stack([np.arange(links), np.arange(1, n)], axis=1),
                          np.full(links, ea / rest), np.full(links, rest), damping=5.0)
    dt = 0.9 * chain.stable_dt()
    advance(chain, cloth_params(), int(6.0 / dt), dt)
    assert np.abs(chain.velocities).max() < 1e-4  # at rest
    arc = float(np.linalg.norm(np.diff(chain.positions, axis=0), axis=1).sum())
    sag = 5.0 - float(chain.positions[:, 1].min())
    assert sag == pytest.approx(catenary_sag(span, arc), rel=0.01)
    assert arc == pytest.approx(2.4, rel=2e-3)  # stiff: it barely stretched


def swinging_sheet():
    """A small sheet fixed along one edge, let go horizontal: swings under gravity."""
    material = ClothMaterial(ea=(2.0, 0.6, 0.2), tau=(None, None, None), damping=0.0, wind=0.0)
    return grid_cloth("sheet", (0.0, 1.0, 0.0), (0.5, 0.0, 0.0), (0.0, 0.0, 0.5), (6, 6), 0.2,
                      material)


def test_an_undamped_cloth_does_not_gain_energy_over_100k_steps():
    sheet = swinging_sheet()
    dt = 0.25 * sheet.stable_dt()
    prm = cloth_params(iterations=0)
    e0 = sheet.energy()
    energies = []
    for _ in range(100):
        advance(sheet, prm, 1000, dt)
        energies.append(sheet.energy())
    energies = np.array(energies)
    swing = float(sheet.masses.sum()) * GRAVITY * 0.5  # energy of the fall
    assert sheet.substeps == 100_000
    assert np.isfinite(energies).all()
    assert energies.max() - e0 < 0.02 * swing  # symplectic Euler's bounded wobble
    trend = np.polyfit(np.arange(100), energies, 1)[0] * 100
    assert abs(trend) < 0.005 * swing  # and no drift over the 100k steps
    assert abs(energies[-10:].mean() - energies[:10].mean()) < 0.005 * swing


def hanging_sheet(tau):
    material = ClothMaterial(ea=(0.3, 0.1, 0.05), tau=(tau, tau, None), damping=0.5, wind=0.0)
    return grid_cloth("sheet", (0.0, 5.0, 0.0), (0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (16, 16), 0.3,
                      material)


def worst_strain(sheet, iterations: int) -> tuple[float, float]:
    """Largest structural/shear strain over 1 s of hanging, and the last reported residual."""
    dt = 0.9 * sheet.stable_dt()
    worst, residual = 0.0, 0.0
    for _ in range(60):
        stats = advance(sheet, cloth_params(iterations=iterations), 10, dt)
        worst = max(worst, sheet.strains("structural").max(), sheet.strains("shear").max())
        residual = float(stats[3])
    return worst, residual


def test_provot_holds_structural_and_shear_strain_at_ten_percent():
    """Gauss-Seidel rounds of the constraint converge on the bound; the residual says how far."""
    free = hanging_sheet(None)
    advance(free, cloth_params(iterations=0), 600, 0.9 * free.stable_dt())
    assert free.strains("structural").max() > 1.4  # the soft sheet alone stretches far
    few, few_residual = worst_strain(hanging_sheet(0.10), 5)
    many, many_residual = worst_strain(hanging_sheet(0.10), 200)
    assert many <= 1.10 + 5e-4
    assert 1.12 < few < 1.2  # five rounds leave a few percent over
    assert few_residual > 10 * many_residual  # and the reported residual shows it
    held = hanging_sheet(0.10)
    worst_strain(held, 200)
    assert held.strains("structural").max() > 1.099  # the constraint is what holds it
    assert held.strains("flexion").max() > 1.10  # flexion is left free, as in the seed


def test_provot_moves_only_the_free_end_and_never_two_fixed_ends():
    from game.physics import kernels as K

    pos = np.array([[0.0, 0, 0], [2.0, 0, 0], [4.0, 0, 0], [6.0, 0, 0]])
    vel = np.zeros_like(pos)
    inv_mass = np.array([0.0, 1.0, 1.0, 0.0])
    springs = np.array([[0, 1], [1, 2], [2, 3]], dtype=np.int32)
    rest = np.ones(3)
    # case "both free" first, so its result does not depend on the others
    order = np.array([1, 0, 2])
    sp = springs[order].copy()
    one_run = np.array([[0, 1]], dtype=np.int32)  # (first, count): the one spring passed
    K.provot_pass(pos, vel, inv_mass, sp[:1], one_run, rest, np.full(1, 1.1), 1, 1.0, True)
    assert pos[1, 0] == pytest.approx(2.45) and pos[2, 0] == pytest.approx(3.55)  # both move
    K.provot_pass(pos, vel, inv_mass, sp[1:2], one_run, rest, np.full(1, 1.1), 1, 1.0, True)
    assert pos[0, 0] == 0.0 and pos[1, 0] == pytest.approx(1.1)  # only the free end
    fixed = np.array([[0.0, 0, 0], [5.0, 0, 0]])
    K.provot_pass(fixed, np.zeros((2, 3)), np.zeros(2), springs[:1], one_run, rest,
                  np.full(1, 1.1), 1, 1.0, True)
    assert fixed[1, 0] == 5.0  # both fixed: untouched
    assert vel[1, 0] == pytest.approx(0.45 + (1.1 - 2.45))  # velocities follow the correction
