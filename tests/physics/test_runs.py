"""The force kernels' index runs: they cover every spring and triangle once, and the result does
not depend on how the items fall into runs (only the order of a force sum's terms changes)."""

from __future__ import annotations

import numpy as np

from game.physics import kernels as K
from game.physics.cloth import ClothMaterial, grid_cloth, index_runs


def test_index_runs_of_a_grid_patch_follow_its_rows():
    ids = np.arange(4 * 5).reshape(4, 5)
    # [i,j]-[i,j+1] springs of a 4 x 5 patch: four rows of four, then a jump to the next row
    pairs = np.stack([ids[:, :-1].ravel(), ids[:, 1:].ravel()], axis=1)
    runs = index_runs(pairs)
    assert runs.tolist() == [[0, 4], [4, 4], [8, 4], [12, 4]]
    # [i,j]-[i+1,j]: one run over the whole direction
    down = np.stack([ids[:-1, :].ravel(), ids[1:, :].ravel()], axis=1)
    assert index_runs(down).tolist() == [[0, 15]]
    assert index_runs(np.zeros((0, 2), dtype=np.int32)).shape == (0, 2)


def test_runs_cover_every_spring_and_triangle_once():
    material = ClothMaterial(ea=(0.5, 0.15, 0.05), tau=(0.1, 0.1, None), damping=0.3, wind=3.0)
    cloth = grid_cloth("flag", (0.0, 2.0, 0.0), (0.9, 0.0, 0.2), (0.0, -0.6, 0.1), (12, 9),
                       0.13, material)
    for items, runs in ((cloth.springs, cloth.spring_runs),
                        (cloth.triangles, cloth.triangle_runs)):
        assert runs[:, 1].sum() == len(items)
        assert np.array_equal(runs[1:, 0], np.cumsum(runs[:, 1])[:-1])
        assert len(runs) < len(items) / 4  # a grid comes in long runs, not one by one
        for first, count in runs:
            step = np.diff(items[first:first + count], axis=0)
            assert (step == 1).all()


def _one_substep(cloth, springs, stiffness, rest, triangles) -> tuple[np.ndarray, np.ndarray]:
    pos = cloth.positions.copy()
    vel = cloth.velocities.copy()
    work = np.zeros((6, len(pos)))
    normals = np.zeros_like(pos)
    K.vertex_normals(pos, triangles, index_runs(triangles), normals, work)
    K.cloth_forces_integrate(pos, vel, cloth.inv_mass, cloth.masses, springs,
                             index_runs(springs), stiffness, rest, cloth.wind_coefficient,
                             cloth.skin_coefficient, cloth.damping, 6.0, 0.5, -2.0, 9.81,
                             0.5 * cloth.stable_dt(), work, normals)
    return pos, vel


def test_shuffled_items_runs_of_one_give_the_same_step_to_rounding():
    material = ClothMaterial(ea=(0.5, 0.15, 0.05), tau=(0.1, 0.1, None), damping=0.3, wind=3.0)
    cloth = grid_cloth("flag", (0.0, 2.0, 0.0), (0.9, 0.0, 0.2), (0.0, -0.6, 0.1), (12, 9),
                       0.13, material)
    rng = np.random.default_rng(5)
    cloth.positions += rng.normal(0.0, 0.01, cloth.positions.shape) * (~cloth.pinned)[:, None]
    cloth.velocities += rng.normal(0.0, 0.5, cloth.positions.shape) * (~cloth.pinned)[:, None]
    pos, vel = _one_substep(cloth, cloth.springs, cloth.stiffness, cloth.rest_length,
                            cloth.triangles)
    order = rng.permutation(len(cloth.springs))
    flip = rng.random(len(order)) < 0.5  # either end first: the spring is the same
    springs = cloth.springs[order].copy()
    springs[flip] = springs[flip][:, ::-1]
    tri_order = rng.permutation(len(cloth.triangles))
    triangles = np.ascontiguousarray(cloth.triangles[tri_order])
    assert len(index_runs(springs)) > 0.9 * len(springs)  # nearly all runs of one now
    pos2, vel2 = _one_substep(cloth, np.ascontiguousarray(springs),
                              np.ascontiguousarray(cloth.stiffness[order]),
                              np.ascontiguousarray(cloth.rest_length[order]), triangles)
    assert np.abs(pos - cloth.positions).max() > 1e-6  # the step moved the cloth
    assert np.allclose(pos, pos2, rtol=0, atol=1e-13)
    assert np.allclose(vel, vel2, rtol=0, atol=1e-10)
    # and the same arrays give the same step bit for bit
    pos3, vel3 = _one_substep(cloth, cloth.springs, cloth.stiffness, cloth.rest_length,
                              cloth.triangles)
    assert np.array_equal(pos, pos3) and np.array_equal(vel, vel3)
