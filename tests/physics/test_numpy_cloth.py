"""The benchmark's numpy cloth and the numba kernel compute the same substep."""

from __future__ import annotations

import numpy as np

from game.physics import kernels as K
from game.physics.cloth import ClothMaterial, grid_cloth
from game.physics.numpy_cloth import NumpyCloth


def test_numpy_and_numba_substeps_agree_to_rounding():
    material = ClothMaterial(ea=(0.5, 0.15, 0.05), tau=(0.1, 0.1, None), damping=0.3, wind=3.0)
    cells = (12, 9)
    cloth = grid_cloth("flag", (0.0, 2.0, 0.0), (0.9, 0.0, 0.2), (0.0, -0.6, 0.1), cells, 0.13,
                       material)
    rng = np.random.default_rng(3)
    cloth.positions += rng.normal(0.0, 0.01, cloth.positions.shape) * (~cloth.pinned)[:, None]
    cloth.velocities += rng.normal(0.0, 0.5, cloth.positions.shape) * (~cloth.pinned)[:, None]
    ref = NumpyCloth(cloth, (cells[0] + 1, cells[1] + 1))
    wind = np.array([6.0, 0.5, -2.0])
    dt = 0.5 * cloth.stable_dt()
    for _ in range(20):
        K.vertex_normals(cloth.positions, cloth.triangles, cloth.triangle_runs, cloth.normals,
                         cloth.force)
        K.cloth_forces_integrate(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.masses,
                                 cloth.springs, cloth.spring_runs, cloth.stiffness,
                                 cloth.rest_length, cloth.wind_coefficient, cloth.skin_coefficient,
                                 cloth.damping,
                                 *wind, 9.81, dt, cloth.force, cloth.normals)
        ref.update_normals()
        ref.substep(wind, 9.81, dt)
    moved = np.abs(cloth.positions - cloth.rest_positions).max()
    assert moved > 0.01  # the step did something
    assert np.allclose(ref.pos.reshape(-1, 3), cloth.positions, rtol=0, atol=1e-12)
    assert np.allclose(ref.vel.reshape(-1, 3), cloth.velocities, rtol=0, atol=1e-9)
    assert np.allclose(ref.normals.reshape(-1, 3), cloth.normals, atol=1e-12)
