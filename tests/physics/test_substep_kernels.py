"""Issue 19's cloth substep kernels against the frozen ones from before it
(game.bench.reference_cloth). The run-by-run kernels give the same results bit for bit; a grid
patch's forces (a flag's, and the net's patches': kernels.grid_forces_integrate) sum each
mass's terms in another order, so they match to rounding, within a stated tolerance; a flag's
constraint pass (kernels.grid_provot_pass) and normals (kernels.grid_normal_sums) are the old
ones bit for bit. The same inputs give the same outputs bit for bit, run to run, on both paths."""

from __future__ import annotations

import numpy as np
import pytest

from game.bench import reference_cloth as R
from game.bench.physics import bench_cloth
from game.physics import get_preset
from game.physics import kernels as K
from game.physics.cloth import (
    G_INFO,
    G_LIMIT,
    G_OTHER,
    G_REST,
    G_STEPS,
    G_STIFF,
    GRID_DIRECTIONS,
    INFO_OTHER,
    INFO_PATCHES,
    INFO_STEPS,
    INFO_TABLE,
    N_GRID_ROWS,
    grid_springs,
    index_runs,
)
from game.physics.constants import GRAVITY
from game.physics.goal import build_net


def _substep(cloth, dt, normals_k, forces_k, provot_k) -> float:
    normals_k(cloth.positions, cloth.triangles, cloth.triangle_runs, cloth.normals, cloth.force)
    forces_k(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.masses, cloth.springs,
             cloth.spring_runs, cloth.stiffness, cloth.rest_length, cloth.wind_coefficient,
             cloth.skin_coefficient, cloth.damping, 3.0, 0.5, 1.0, GRAVITY, dt, cloth.force,
             cloth.normals)
    return provot_k(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.springs,
                    cloth.spring_runs, cloth.rest_length, cloth.max_length, cloth.n_constrained,
                    1.0 / dt, True)


NEW = (K.vertex_normals, K.cloth_forces_integrate, K.provot_pass)
OLD = (R.old_vertex_normals, R.old_forces_integrate, R.old_provot_pass_runs)


def _swinging_cloth(skin: float = 0.002):
    cloth, _ = bench_cloth(24)
    cloth.skin_coefficient[:] = skin  # the skin-friction term too (0: the grid step skips it)
    dt = 0.5 * cloth.stable_dt()
    for _ in range(150):
        _substep(cloth, dt, *NEW)
    # a jolt: springs over their limit for the constraint to correct
    rng = np.random.default_rng(3)
    cloth.positions += rng.normal(0.0, 0.01, cloth.positions.shape) * (~cloth.pinned)[:, None]
    return cloth, dt


def test_new_substeps_give_the_old_kernels_results_bit_for_bit():
    # every change keeps each sum's terms in the old order, so not even rounding differs
    cloth, dt = _swinging_cloth()
    twin_pos, twin_vel = cloth.positions.copy(), cloth.velocities.copy()
    start = cloth.positions.copy()
    worst_new = [_substep(cloth, dt, *NEW) for _ in range(30)]
    new_pos, new_vel, new_normals = (cloth.positions.copy(), cloth.velocities.copy(),
                                     cloth.normals.copy())
    cloth.positions[:], cloth.velocities[:] = twin_pos, twin_vel
    worst_old = [_substep(cloth, dt, *OLD) for _ in range(30)]
    assert np.abs(new_pos - start).max() > 1e-5  # the cloth moved
    assert worst_old[0] > 0.0  # the constraint had springs to correct
    assert worst_new == worst_old
    assert np.array_equal(new_normals, cloth.normals)
    assert np.array_equal(new_pos, cloth.positions)
    assert np.array_equal(new_vel, cloth.velocities)


def test_constraint_pass_is_the_old_one_bit_for_bit_on_a_stretched_cloth():
    cloth, dt = _swinging_cloth()
    cloth.inv_mass[100] *= 2.0  # a free mass: unequal masses take the general share
    assert cloth.inv_mass[100] > 0.0
    pos, vel = cloth.positions.copy(), cloth.velocities.copy()
    args = (cloth.inv_mass, cloth.springs, cloth.spring_runs, cloth.rest_length,
            cloth.max_length, cloth.n_constrained, 1.0 / dt, True)
    worst_new = K.provot_pass(pos, vel, *args)
    worst_old = R.old_provot_pass_runs(cloth.positions, cloth.velocities, *args)
    assert worst_old > 0.01  # many springs were over their limit
    assert worst_new == worst_old
    assert np.array_equal(pos, cloth.positions) and np.array_equal(vel, cloth.velocities)


def test_tether_pass_pulls_a_far_mass_back_to_its_limit():
    pos = np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0], [0.6, 0.8, 0.0]])
    vel = np.zeros_like(pos)
    start = np.array([0, 0, 1, 2], dtype=np.int32)  # mass 0 has none; 1 and 2 one each
    anchor = np.array([0, 0], dtype=np.int32)
    tether = np.array([2.5, 2.5])
    K.tether_pass(pos, vel, start, anchor, tether, 10.0, True)
    assert np.allclose(pos[1], [1.5, 2.0, 0.0])  # 5 m away -> 2.5 m, along the line
    assert np.allclose(vel[1], [-15.0, -20.0, 0.0])
    assert np.array_equal(pos[2], [0.6, 0.8, 0.0])  # 1 m: inside its limit, untouched


def test_substeps_are_deterministic_run_to_run():
    results = []
    for _ in range(2):
        cloth, dt = _swinging_cloth()
        for _ in range(20):
            _substep(cloth, dt, *NEW)
        results.append((cloth.positions.copy(), cloth.velocities.copy()))
    assert np.array_equal(results[0][0], results[1][0])
    assert np.array_equal(results[0][1], results[1][1])


def _normals_both_ways(cloth):
    """(this tree's normals, the frozen pre-19 kernel's) of a cloth as it stands."""
    new = np.full_like(cloth.normals, np.nan)  # every entry must be written
    old = np.full_like(cloth.normals, np.nan)
    K.vertex_normals(cloth.positions, cloth.triangles, cloth.triangle_runs, new, cloth.force)
    R.old_vertex_normals(cloth.positions, cloth.triangles, cloth.triangle_runs, old,
                         cloth.force)
    return new, old


def test_a_flag_gathers_its_normals_from_the_grid_bit_for_bit_as_the_scatter_did():
    cloth, _ = _swinging_cloth()  # 24 x 24 masses, swung and jolted: no two cells alike
    assert K.grid_columns(len(cloth.positions), cloth.triangles, cloth.triangle_runs) == 24
    new, old = _normals_both_ways(cloth)
    assert np.isfinite(old).all() and np.abs(old).max() > 0.5
    assert np.array_equal(new.view(np.int64), old.view(np.int64))  # zero signs too


def test_the_nets_normals_are_the_scatters_bit_for_bit():
    net = build_net(get_preset("medium"))
    rng = np.random.default_rng(5)
    net.positions += rng.normal(0.0, 0.02, net.positions.shape) * (net.inv_mass > 0)[:, None]
    assert K.grid_columns(len(net.positions), net.triangles, net.triangle_runs) == 0
    new, old = _normals_both_ways(net)
    assert np.isfinite(old).all() and np.abs(old).max() > 0.5
    assert np.array_equal(new.view(np.int64), old.view(np.int64))


def test_a_grid_with_one_triangle_turned_round_is_no_grid():
    cloth, _ = bench_cloth(8)
    tri = cloth.triangles.copy()
    tri[5, 1], tri[5, 2] = tri[5, 2], tri[5, 1]
    runs = index_runs(tri)
    assert K.grid_columns(len(cloth.positions), cloth.triangles, cloth.triangle_runs) == 8
    assert K.grid_columns(len(cloth.positions), tri, runs) == 0


# --- the grid path (a flag, the bench cloth): kernels.cloth_forces / constraint_pass over
# Cloth.spring_grid. Its forces sum each mass's terms in another order than the run-by-run
# scatter, so the results differ from the frozen kernels by rounding, and are held to them
# with a tolerance; its constraint pass and its normals are the old ones bit for bit.

def _grid_substep(cloth, dt, grid_path: bool) -> float:
    nv, grid = cloth.spring_grid if grid_path else (None, None)
    K.vertex_normals(cloth.positions, cloth.triangles, cloth.triangle_runs, cloth.normals,
                     cloth.force)
    K.cloth_forces(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.masses,
                   cloth.springs, cloth.spring_runs, cloth.stiffness, cloth.rest_length, nv, grid,
                   cloth.wind_coefficient, cloth.skin_coefficient, cloth.damping, 3.0, 0.5, 1.0,
                   GRAVITY, dt, cloth.force, cloth.normals)
    return K.constraint_pass(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.springs,
                             cloth.spring_runs, cloth.rest_length, cloth.max_length,
                             cloth.n_constrained, nv, grid, 1.0 / dt, True)


def _old_substep(cloth, dt) -> float:
    return _substep(cloth, dt, *OLD)


def test_a_flag_takes_the_grid_path_and_the_net_its_patches_path():
    cloth, _ = bench_cloth(24)
    nv, grid = cloth.spring_grid
    assert nv == 24 and grid.shape[0] == N_GRID_ROWS
    net = build_net(get_preset("medium"))
    nv, grid = net.spring_grid
    # several patches: a layout of them (nv None: no one patch's grid_provot_pass)
    assert nv is None and grid.shape[0] == N_GRID_ROWS
    assert grid[G_INFO, INFO_PATCHES] == 3  # the roof and the back are one block of masses


def test_the_grid_layout_holds_every_spring_once_with_its_own_numbers():
    cloth, _ = bench_cloth(8)
    nv, grid = cloth.spring_grid
    pad = (grid.shape[1] - len(cloth.positions)) // 2
    for s, (a, b) in enumerate(cloth.springs):
        lo, hi = min(a, b), max(a, b)
        d = GRID_DIRECTIONS.index((hi // nv - lo // nv, hi % nv - lo % nv))
        assert grid[G_STIFF + d, pad + lo] == cloth.stiffness[s]
        assert grid[G_REST + d, pad + lo] == cloth.rest_length[s]
        limit = cloth.max_length[s] if s < cloth.n_constrained else np.inf
        assert grid[G_LIMIT + d, pad + lo] == limit
    # the places without a spring: as many as the layout has beyond the springs
    assert (grid[G_STIFF:G_STIFF + 6] != 0).sum() == len(cloth.springs)


def test_springs_out_of_the_layouts_order_are_no_grid():
    cloth, _ = bench_cloth(8)
    n = len(cloth.positions)
    args = (cloth.stiffness, cloth.rest_length, cloth.max_length, cloth.n_constrained, 8)
    assert grid_springs(n, cloth.springs, *args) is not None
    swapped = cloth.springs.copy()
    swapped[[3, 40]] = swapped[[40, 3]]  # the Gauss-Seidel order is no longer the layout's
    assert grid_springs(n, swapped, *args) is None
    doubled = cloth.springs.copy()
    doubled[5] = doubled[4]
    assert grid_springs(n, doubled, *args) is None


@pytest.mark.parametrize("skin", [0.002, 0.0])
def test_grid_substeps_match_the_frozen_kernels_to_rounding(skin):
    # Each spring's force on a mass is the same number in both; only the order of the (at
    # most 12 + air) terms of a mass's sum differs, so one substep's velocities may differ by
    # a few ulps of the largest term: 1e-12 of the largest velocity is 10^4 ulps above that.
    # Over 200 substeps the differences stay rounding-sized (measured: positions 1.3e-14 m,
    # velocities 2.4e-12 m/s on velocities up to 24 m/s). Without skin friction (the bench
    # cloth, the net) the grid step takes its loop without the skin term's square root.
    cloth, dt = _swinging_cloth(skin)
    start_pos, start_vel = cloth.positions.copy(), cloth.velocities.copy()
    runs = {}
    for grid_path in (True, False):
        cloth.positions[:], cloth.velocities[:] = start_pos, start_vel
        history = []
        for _ in range(200):
            worst = _grid_substep(cloth, dt, True) if grid_path else _old_substep(cloth, dt)
            history.append((cloth.positions.copy(), cloth.velocities.copy(), worst))
        runs[grid_path] = history
    new, old = runs[True], runs[False]
    scale = np.abs(old[0][1]).max()
    assert scale > 1.0  # the jolted cloth moves
    assert old[0][2] > 0.0  # and the constraint corrected springs
    assert np.abs(new[0][1] - old[0][1]).max() <= 1e-12 * scale
    assert np.abs(new[0][0] - old[0][0]).max() <= 1e-14  # a few ulps of 3 m
    assert not np.array_equal(new[0][1], old[0][1])  # it is another order of the sums
    assert np.abs(new[-1][0] - old[-1][0]).max() <= 1e-11
    assert np.abs(new[-1][1] - old[-1][1]).max() <= 1e-9 * scale
    assert np.abs(new[-1][0] - start_pos).max() > 1e-3  # 200 substeps moved it


def test_grid_substeps_are_deterministic_run_to_run():
    results = []
    for _ in range(2):
        cloth, dt = _swinging_cloth()
        for _ in range(30):
            _grid_substep(cloth, dt, True)
        results.append((cloth.positions.copy(), cloth.velocities.copy()))
    assert np.array_equal(results[0][0], results[1][0])
    assert np.array_equal(results[0][1], results[1][1])


def test_the_grid_constraint_pass_is_the_old_one_bit_for_bit():
    cloth, dt = _swinging_cloth()
    cloth.inv_mass[100] *= 2.0  # unequal masses take the general share
    nv, grid = cloth.spring_grid
    pos, vel = cloth.positions.copy(), cloth.velocities.copy()
    worst_new = K.grid_provot_pass(pos, vel, cloth.inv_mass, nv, grid, 1.0 / dt, True)
    worst_old = R.old_provot_pass(cloth.positions, cloth.velocities, cloth.inv_mass,
                                  cloth.springs, cloth.rest_length, cloth.max_length,
                                  cloth.n_constrained, 1.0 / dt, True)
    assert worst_old > 0.01
    assert worst_new == worst_old
    assert np.array_equal(pos, cloth.positions) and np.array_equal(vel, cloth.velocities)


# --- the net's patches (Cloth.grid_patches, cloth.patch_layout): the roof and back, and the
# two sides without the edges they share, each a block of masses first + i nv + j whose
# springs kernels.grid_forces_integrate gathers per mass; the seams go spring by spring. Its
# constraint (kernels.patch_provot_pass) searches a patch's whole direction over its layout
# row where the Gauss-Seidel order allows, the rest run by run: provot_pass bit for bit.

def _net_layout():
    net = build_net(get_preset("medium"))
    return net, net.spring_grid[1]


def test_the_net_layout_holds_every_spring_once_with_its_own_numbers():
    net, grid = _net_layout()
    info = grid[G_INFO]
    patches = int(info[INFO_PATCHES])
    table = info[INFO_TABLE:INFO_TABLE + 4 * patches].reshape(patches, 4).astype(int)
    assert table[0, 0] == 0 and table[:, 1].sum() == len(net.positions)
    assert (table[1:, 0] == table[:-1, 0] + table[:-1, 1]).all()  # in mass order, no gap
    placed = 0
    for s, (a, b) in enumerate(net.springs):
        lo, hi = min(a, b), max(a, b)
        q = np.searchsorted(table[:, 0], lo, side="right") - 1
        first, count, nv, column = table[q]
        la, lb = lo - first, hi - first
        key = (lb // nv - la // nv, lb % nv - la % nv)
        if lb < count and key in GRID_DIRECTIONS:
            d = GRID_DIRECTIONS.index(key)
            if grid[G_STIFF + d, column + la] == net.stiffness[s]:
                assert grid[G_REST + d, column + la] == net.rest_length[s]
                placed += 1
                continue
        # not in a patch's grid (or its place taken by a spring on the same pair): a seam
        row = np.flatnonzero((grid[G_OTHER, :int(info[INFO_OTHER])] == net.springs[s, 0])
                             & (grid[G_OTHER + 1, :int(info[INFO_OTHER])] == net.springs[s, 1]))
        assert len(row) == 1
        assert grid[G_OTHER + 2, row[0]] == net.stiffness[s]
        assert grid[G_OTHER + 3, row[0]] == net.rest_length[s]
    others = int(info[INFO_OTHER])
    assert placed + others == len(net.springs)
    assert (grid[G_STIFF:G_STIFF + 6] != 0).sum() == placed
    assert 0 < others < len(net.springs) // 20  # the seams are few


def _net_substep(net, grid, dt, normals=True) -> None:
    if normals:
        K.vertex_normals(net.positions, net.triangles, net.triangle_runs, net.normals, net.force)
    K.cloth_forces(net.positions, net.velocities, net.inv_mass, net.masses, net.springs,
                   net.spring_runs, net.stiffness, net.rest_length, None, grid,
                   net.wind_coefficient, net.skin_coefficient, net.damping, 6.0, 0.5, 2.0,
                   GRAVITY, dt, net.force, net.normals)
    K.provot_pass(net.positions, net.velocities, net.inv_mass, net.springs, net.spring_runs,
                  net.rest_length, net.max_length, net.n_constrained, 1.0 / dt, True)


def _jolted_net():
    net, grid = _net_layout()
    rng = np.random.default_rng(5)
    free = (~net.pinned)[:, None]
    net.positions += rng.normal(0.0, 0.01, net.positions.shape) * free
    net.velocities += rng.normal(0.0, 2.0, net.positions.shape) * free
    return net, grid, 0.25 / 60


def _net_runs(net, grid, substeps):
    start_pos, start_vel = net.positions.copy(), net.velocities.copy()
    runs = {}
    for path, layout in (("grid", grid), ("runs", None)):
        net.positions[:], net.velocities[:] = start_pos, start_vel
        history = []
        for _ in range(substeps):
            _net_substep(net, layout, 0.25 / 60)
            history.append((net.positions.copy(), net.velocities.copy()))
        runs[path] = history
    return runs["grid"], runs["runs"], start_pos


def test_the_nets_grid_forces_match_the_run_by_run_kernels_to_rounding():
    # As on a flag: each spring's force is the same number, only a mass's sum of its (at
    # most 12 in its patch + a few seams + air) terms goes in another order. Measured: one
    # substep 4e-14 m/s on velocities up to 10 m/s; 200 substeps 3e-14 m and 9e-13 m/s.
    net, grid, _ = _jolted_net()
    new, old, start = _net_runs(net, grid, 200)
    scale = np.abs(old[0][1]).max()
    assert scale > 1.0
    assert np.abs(new[0][1] - old[0][1]).max() <= 1e-12 * scale
    assert np.abs(new[0][0] - old[0][0]).max() <= 1e-14
    assert not np.array_equal(new[0][1], old[0][1])  # it is another order of the sums
    assert np.abs(new[-1][0] - old[-1][0]).max() <= 1e-11
    assert np.abs(new[-1][1] - old[-1][1]).max() <= 1e-9 * scale
    assert np.abs(new[-1][0] - start).max() > 1e-2  # 200 substeps moved it


def test_the_nets_tolerance_catches_a_missing_seam():
    # the bound above is tight enough to see the seams: the layout without their springs
    # (the sides then hang from the roof and the back by nothing but their pins) fails it
    net, grid, dt = _jolted_net()
    cut = grid.copy()
    cut[G_INFO, INFO_OTHER] = 0
    start_pos, start_vel = net.positions.copy(), net.velocities.copy()
    _net_substep(net, cut, dt)
    without = net.velocities.copy()
    net.positions[:], net.velocities[:] = start_pos, start_vel
    _net_substep(net, None, dt)
    assert np.abs(without - net.velocities).max() > 1e-6 * np.abs(net.velocities).max()


def test_the_nets_grid_substeps_are_deterministic_run_to_run():
    results = []
    for _ in range(2):
        net, grid, dt = _jolted_net()
        for _ in range(30):
            _net_substep(net, grid, dt)
        results.append((net.positions.copy(), net.velocities.copy()))
    assert np.array_equal(results[0][0], results[1][0])
    assert np.array_equal(results[0][1], results[1][1])


def test_the_nets_constraint_over_its_patches_is_provot_pass_bit_for_bit():
    net, grid, dt = _jolted_net()
    net.positions += 0.01 * np.random.default_rng(8).normal(size=net.positions.shape) * (
        ~net.pinned)[:, None]
    steps = grid[G_STEPS, :4 * int(grid[G_INFO, INFO_STEPS])].reshape(-1, 4)
    assert (steps[:, 0] >= 0).any() and (steps[:, 0] < 0).any()  # rows searched and runs
    pos, vel = net.positions.copy(), net.velocities.copy()
    for _ in range(3):  # a pass after a pass: the corrections' pushes are corrected too
        worst_new = K.constraint_pass(pos, vel, net.inv_mass, net.springs, net.spring_runs,
                                      net.rest_length, net.max_length, net.n_constrained, None,
                                      grid, 1.0 / dt, True)
        worst_old = K.provot_pass(net.positions, net.velocities, net.inv_mass, net.springs,
                                  net.spring_runs, net.rest_length, net.max_length,
                                  net.n_constrained, 1.0 / dt, True)
        assert worst_new == worst_old
        assert np.array_equal(pos, net.positions) and np.array_equal(vel, net.velocities)
    assert worst_old > 0.01  # springs were over their limit to the last pass
